#include "engine/particles.hpp"

namespace thicken {

namespace {
template <class Vector>
void permute_one(Vector& v, std::span<const std::int32_t> order, Vector& scratch) {
  scratch.resize(v.size());
  for (std::size_t k = 0; k < order.size(); ++k) scratch[k] = v[order[k]];
  v.swap(scratch);
}
}  // namespace

void Particles::resize(std::size_t n) {
  for (auto* v : {&x, &y, &z, &vx, &vy, &vz, &wx, &wy, &wz, &fx, &fy, &fz, &tx, &ty, &tz, &dx, &dy, &dz})
    v->assign(n, 0.0);
  tag.resize(n);
  for (std::size_t i = 0; i < n; ++i) tag[i] = static_cast<std::int32_t>(i);
}

void Particles::permute(std::span<const std::int32_t> order) {
  HugePageVector<double> scratch;
  for (auto* v : {&x, &y, &z, &vx, &vy, &vz, &wx, &wy, &wz, &fx, &fy, &fz, &tx, &ty, &tz, &dx, &dy, &dz})
    permute_one(*v, order, scratch);
  HugePageVector<std::int32_t> iscratch;
  permute_one(tag, order, iscratch);
}

}  // namespace thicken
