#pragma once
// Small snapshot builders shared by the analysis tests.
#include <cmath>
#include <cstdint>
#include <random>

#include <vector>

#include "analysis/analyzer.hpp"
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
inline Snapshot random_config(std::size_t n, double L, std::uint64_t seed, bool polydisperse, double le_offset) {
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

// Random site percolation on a simple cubic lattice of L^3 sites (p_c = 0.3116): the spanning
// probability by each criterion at each p over `reps` realisations.
struct Curve {
  std::vector<double> wrap, slab;
};

// Common random numbers: one uniform per site per realisation, site occupied when u < p, so all p
// of a realisation are nested and the curves are smooth in p.
inline Curve spanning_curve(int L, int reps, const std::vector<double>& ps, std::uint64_t seed) {
  AnalysisOptions o;
  o.k = {0};
  o.slab_width = 0.99;  // one slab per lattice plane
  Analyzer an(o);
  Curve c{std::vector<double>(ps.size(), 0.0), std::vector<double>(ps.size(), 0.0)};
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  const int n = L * L * L;
  std::vector<double> u(n);
  Snapshot s;
  s.L[0] = s.L[1] = s.L[2] = L * 0.99;
  for (int r = 0; r < reps; ++r) {
    for (auto& v : u) v = uni(rng);
    for (std::size_t q = 0; q < ps.size(); ++q) {
      s.x.clear();
      s.y.clear();
      s.z.clear();
      for (int i = 0; i < n; ++i) {
        if (u[i] >= ps[q]) continue;
        s.x.push_back((i % L + 0.5) * 0.99);
        s.y.push_back((i / L % L + 0.5) * 0.99);
        s.z.push_back((i / (L * L) + 0.5) * 0.99);
      }
      const KResult k = an.analyze(s).kneighbour[0];
      c.wrap[q] += k.percolating_wrap;
      c.slab[q] += k.percolating_slab;
    }
  }
  for (std::size_t q = 0; q < ps.size(); ++q) {
    c.wrap[q] /= reps;
    c.slab[q] /= reps;
  }
  return c;
}

}  // namespace thicken::analysis::testing
