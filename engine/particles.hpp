#pragma once
// Particle state as structure-of-arrays, kept in spatial (cell) order; tag = the particle's
// permanent identity (its index in the input), used for noise keys and output order.
#include <cstdint>
#include <span>
#include <vector>

#include "engine/huge_page_vector.hpp"

namespace thicken {

struct Particles {
  HugePageVector<double> x, y, z;     // wrapped positions in [0, L)
  HugePageVector<double> vx, vy, vz;  // lab-frame velocities
  HugePageVector<double> wx, wy, wz;  // angular velocities
  HugePageVector<double> fx, fy, fz;  // pair forces
  HugePageVector<double> tx, ty, tz;  // pair torques
  HugePageVector<double> dx, dy, dz;  // non-affine displacement since the last list build
  HugePageVector<std::int32_t> tag;

  std::size_t size() const { return x.size(); }
  void resize(std::size_t n);
  // Reorders every per-particle array: new[k] = old[order[k]].
  void permute(std::span<const std::int32_t> order);
};

}  // namespace thicken
