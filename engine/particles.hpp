#pragma once
// Particle state as structure-of-arrays, kept in spatial (cell) order; tag = the particle's
// permanent identity (its index in the input), used for noise keys and output order.
#include <cstdint>
#include <vector>

namespace thicken {

struct Particles {
  std::vector<double> x, y, z;     // wrapped positions in [0, L)
  std::vector<double> vx, vy, vz;  // lab-frame velocities
  std::vector<double> wx, wy, wz;  // angular velocities
  std::vector<double> fx, fy, fz;  // pair forces
  std::vector<double> tx, ty, tz;  // pair torques
  std::vector<double> dx, dy, dz;  // non-affine displacement since the last list build
  std::vector<std::int32_t> tag;

  std::size_t size() const { return x.size(); }
  void resize(std::size_t n);
  // Reorders every per-particle array: new[k] = old[order[k]].
  void permute(const std::vector<std::int32_t>& order);
};

}  // namespace thicken
