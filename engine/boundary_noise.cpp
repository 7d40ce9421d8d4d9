#include "engine/boundary_noise.hpp"

#include <algorithm>
#include <cmath>

#include "engine/fast_log.hpp"
#include "engine/contact_dashpot.hpp"
#include "engine/pair_noise.hpp"

namespace thicken {

std::int64_t BoundaryNoise::apply(Particles& p, const Box& box, const PairList& list, std::uint64_t step) const {
  const Physics& ph = phys_;
  const double a = ph.radius, inv_a = 1.0 / a, cut2 = ph.cutoff * ph.cutoff;
  const double noise_scale = std::sqrt(2 * ph.kT / ph.dt);
  const double sqrt_c_shear = std::sqrt(ph.c_shear), sqrt_c_pump = std::sqrt(ph.c_pump);
  const double c_squeeze_log = ph.squeeze_log ? ph.c_squeeze * 0.9 : 0.0;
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
      if (!(r2 < cut2)) continue;
      // The pass's coefficients for this gap (pair_forces.cpp), so that its draw is rebuilt exactly.
      const double r = std::sqrt(r2), inv_r = 1.0 / r;
      const double nx = dx * inv_r, ny = dy * inv_r, nz = dz * inv_r;
      const double xi = lubrication_xi(-(2 * a - r) * inv_a, ph.lub_gap_shift(), ph.lub_delta);
      const double Lg = 0.0 - log_branch_free(std::min(xi, 1.0));
      const double X = 1.0 / xi;
      const double a_sq = ph.c_squeeze * X + c_squeeze_log * Lg + dashpot_in_contact(2 * a - r, ph.c_dash);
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
