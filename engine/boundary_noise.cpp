#include "engine/boundary_noise.hpp"

#include <cmath>

#include "engine/contact_law.hpp"
#include "engine/lubrication_law.hpp"
#include "engine/pair_noise.hpp"

namespace thicken {

std::int64_t BoundaryNoise::apply(Particles& p, const Box& box, const PairList& list, std::uint64_t step) const {
  const Physics& ph = phys_;
  const double a = ph.radius;
  const double noise_scale = std::sqrt(2 * ph.kT / ph.dt);
  const double sqrt_c_shear = std::sqrt(ph.c_shear), sqrt_c_pump = std::sqrt(ph.c_pump);
  // The pass's laws (pair_forces.cpp), so that its draw is rebuilt exactly.
  const LubricationLaw lub_law(ph);
  const ContactLaw contact_law(ph);
  std::int64_t crossed = 0;
  const auto n = static_cast<std::int64_t>(p.size());
  for (std::int64_t i = 0; i < n; ++i)
    for (std::int32_t q = list.row[i]; q < list.row[i + 1]; ++q) {
      const std::int32_t j = list.col[q];
      const double rx = p.x[j] - p.x[i], ry = p.y[j] - p.y[i], rz = p.z[j] - p.z[i];
      double dx = rx, dy = ry, dz = rz;
      box.minimum_image_select(dx, dy, dz);
      if (dx == rx && dy == ry && dz == rz) continue;  // inside the box: LAMMPS' noise is opposite too
      const double r2 = dx * dx + dy * dy + dz * dz;
      if (!lub_law.acts(r2)) continue;
      const double r = std::sqrt(r2), inv_r = 1.0 / r;
      const double nx = dx * inv_r, ny = dy * inv_r, nz = dz * inv_r;
      const double overlap = 2 * a - r;
      const LubricationResistance c = lub_law.resistance(r2, overlap);
      const double a_sq = c.squeeze + contact_law.dashpot(overlap);
      const double Lg = c.log;
      const std::uint64_t key = list.noise_key[q];
      const double sgn = list.noise_flip[q] ? -noise_scale : noise_scale;
      double g[8], h[8];
      pass_.unit8(step, static_cast<std::uint32_t>(key >> 32), static_cast<std::uint32_t>(key), g);
      mirror_.unit8(step, static_cast<std::uint32_t>(key >> 32), static_cast<std::uint32_t>(key), h);
      const PairNoise was = pair_noise(g, sgn, noise_scale, a_sq, Lg, sqrt_c_shear, sqrt_c_pump, nx, ny, nz, a);
      const PairNoise own = pair_noise(h, sgn, noise_scale, a_sq, Lg, sqrt_c_shear, sqrt_c_pump, nx, ny, nz, a);
      // j had -b and torque nb - q from the pass; it gets -b' and nb' - q' instead.
      p.fx[j] += was.bx - own.bx, p.fy[j] += was.by - own.by, p.fz[j] += was.bz - own.bz;
      p.tx[j] += (own.nbx - own.qx) - (was.nbx - was.qx);
      p.ty[j] += (own.nby - own.qy) - (was.nby - was.qy);
      p.tz[j] += (own.nbz - own.qz) - (was.nbz - was.qz);
      ++crossed;
    }
  return crossed;
}

}  // namespace thicken
