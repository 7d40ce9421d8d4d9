#include "io/deepest_overlap.hpp"

#include <cmath>

#include "engine/lees_edwards.hpp"
#include "engine/pair_list.hpp"

namespace thicken::io {

DeepestOverlap deepest_overlap(const Particles& p, double L, double strain, double diameter) {
  Particles q = p;  // the search sorts the particles into cells: a copy, wrapped into [0, L) for it
  for (auto* c : {&q.x, &q.y, &q.z})
    for (double& v : *c) {
      v -= L * std::floor(v / L);
      if (!(v < L)) v = 0.0;
    }
  Box box;
  box.set_lengths(L, L, L);
  box.set_strain(strain);
  PairList contacts;  // every pair closer than a diameter
  PairListBuilder(false).rebuild(q, box, diameter, strain, contacts);
  DeepestOverlap worst;
  for (std::size_t i = 0; i + 1 < contacts.row.size(); ++i)
    for (std::int32_t k = contacts.row[i]; k < contacts.row[i + 1]; ++k) {
      const std::size_t j = static_cast<std::size_t>(contacts.col[k]);
      double dx = q.x[j] - q.x[i], dy = q.y[j] - q.y[i], dz = q.z[j] - q.z[i];
      box.minimum_image(dx, dy, dz);
      const double depth = diameter - std::sqrt(dx * dx + dy * dy + dz * dz);
      if (depth > worst.depth) worst = {depth, q.tag[i], q.tag[j]};
    }
  return worst;
}

}  // namespace thicken::io
