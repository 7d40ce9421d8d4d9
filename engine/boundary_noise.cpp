#include "engine/boundary_noise.hpp"

#include <cmath>

#include "engine/contact_law.hpp"
#include "engine/lubrication_law.hpp"
#include "engine/pair_noise.hpp"
#include "engine/vec3.hpp"

namespace thicken {

std::int64_t BoundaryNoise::apply(Particles& p, const Box& box, const PairList& list, std::uint64_t step) const {
  const Physics& ph = phys_;
  const double a = ph.radius;
  // The pass's laws (pair_forces.cpp), so that its draw is rebuilt exactly.
  const LubricationLaw lub_law(ph);
  const ContactLaw contact_law(ph);
  const PairNoiseLaw noise_law(ph);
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
      const Vec3 nv{dx * inv_r, dy * inv_r, dz * inv_r};
      const double overlap = 2 * a - r;
      const LubricationResistance c = lub_law.resistance(r2, overlap);
      const double dashpot = contact_law.dashpot(overlap);
      const std::uint64_t key = list.noise_key[q];
      const double sgn = noise_law.signed_scale(list.noise_flip[q]);
      double g[8], h[8];
      pass_.unit8(step, static_cast<std::uint32_t>(key >> 32), static_cast<std::uint32_t>(key), g);
      mirror_.unit8(step, static_cast<std::uint32_t>(key >> 32), static_cast<std::uint32_t>(key), h);
      const PairNoise was = noise_law.force(g, sgn, c, dashpot, nv);
      const PairNoise own = noise_law.force(h, sgn, c, dashpot, nv);
      // j had -b and torque nb - q from the pass; it gets -b' and nb' - q' instead.
      p.fx[j] += was.b.x - own.b.x, p.fy[j] += was.b.y - own.b.y, p.fz[j] += was.b.z - own.b.z;
      p.tx[j] += (own.nb.x - own.q.x) - (was.nb.x - was.q.x);
      p.ty[j] += (own.nb.y - own.q.y) - (was.nb.y - was.q.y);
      p.tz[j] += (own.nb.z - own.q.z) - (was.nb.z - was.q.z);
      ++crossed;
    }
  return crossed;
}

}  // namespace thicken
