#include "apps/engine_snapshot.hpp"

#include <cmath>

#include "engine/contact_law.hpp"
#include "engine/friction_law.hpp"

namespace thicken::app {

void fill_snapshot(const Simulation& sim, analysis::Snapshot& out, bool with_contacts) {
  const Particles& p = sim.particles();
  const Box& box = sim.box();
  const PairList& list = sim.pairs();
  const Physics& ph = sim.physics();
  const std::size_t n = p.size();
  out.strain = sim.strain();
  out.time = sim.time();
  for (int d = 0; d < 3; ++d) out.L[d] = box.L[d];
  out.le_offset = box.offset;
  out.x.resize(n), out.y.resize(n), out.z.resize(n);
  out.radius.clear();
  for (std::size_t i = 0; i < n; ++i) {
    const auto t = p.tag[i];
    out.x[t] = p.x[i], out.y[t] = p.y[i], out.z[t] = p.z[i];
  }
  out.contacts.clear();
  if (!with_contacts) return;
  const ContactLaw contact_law(ph);
  const FrictionLaw friction_law(ph);
  for (std::size_t i = 0; i + 1 < list.row.size(); ++i)
    for (std::int32_t q = list.row[i]; q < list.row[i + 1]; ++q) {
      const std::int32_t j = list.col[q];
      double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i], dz = p.z[j] - p.z[i];
      box.minimum_image(dx, dy, dz);
      const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
      if (r >= 2 * ph.radius) continue;
      const double ft = friction_law.force_magnitude({list.hx[q], list.hy[q], list.hz[q]});
      out.contacts.push_back({p.tag[i], p.tag[j], contact_law.spring(2 * ph.radius - r), ft});
    }
}

}  // namespace thicken::app
