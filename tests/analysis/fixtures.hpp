#pragma once
// Small snapshot builders shared by the analysis tests.
#include <cmath>
#include <cstdint>
#include <random>

#include "analysis/snapshot.hpp"

namespace thicken::analysis::testing {

// Simple cubic lattice of n^3 sites, spacing a, box n a, sites at (i + 0.5) a.
inline Snapshot cubic_lattice(int n, double a) {
  Snapshot s;
  s.L[0] = s.L[1] = s.L[2] = n * a;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        s.x.push_back((i + 0.5) * a);
        s.y.push_back((j + 0.5) * a);
        s.z.push_back((k + 0.5) * a);
      }
  return s;
}

// Uniform random positions in a box of edge L (a dense overlapping "gas"), optional radii.
inline Snapshot random_config(std::size_t n, double L, std::uint64_t seed, bool polydisperse,
                              double le_offset) {
  Snapshot s;
  s.L[0] = L;
  s.L[1] = 0.9 * L;
  s.L[2] = 1.1 * L;
  s.le_offset = le_offset;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (std::size_t i = 0; i < n; ++i) {
    s.x.push_back(u(rng) * s.L[0]);
    s.y.push_back(u(rng) * s.L[1]);
    s.z.push_back(u(rng) * s.L[2]);
    if (polydisperse) s.radius.push_back(0.4 + 0.3 * u(rng));
  }
  return s;
}

}  // namespace thicken::analysis::testing
