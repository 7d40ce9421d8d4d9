// Percolation unit tests of model.md §10 item 13 and the Lees-Edwards wrapping test.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/analyzer.hpp"
#include "fixtures.hpp"

namespace thicken::analysis {
namespace {

AnalysisOptions options(std::vector<int> k, double slab_width, Criterion c) {
  AnalysisOptions o;
  o.k = std::move(k);
  o.slab_width = slab_width;
  o.criterion = c;
  o.kcore = true;
  return o;
}

// Simple cubic, spacing 0.99 d, box a multiple of it: every degree is 6, one cluster that
// percolates along x, y, z for k <= 6 and nothing for k = 7, by both criteria.
TEST(LatticePercolation, SimpleCubic) {
  const int n = 8;
  const Snapshot s = testing::cubic_lattice(n, 0.99);
  for (const Criterion crit : {Criterion::slab, Criterion::wrap}) {
    Analyzer an(options({0, 1, 2, 3, 4, 5, 6, 7}, 0.99, crit));
    const SampleResult r = an.analyze(s);
    EXPECT_EQ(r.n_contacts, 3 * n * n * n);
    EXPECT_DOUBLE_EQ(r.mean_degree, 6.0);
    for (const auto* set : {&r.kneighbour, &r.kcore}) {
      for (const KResult& q : *set) {
        SCOPED_TRACE("k=" + std::to_string(q.k) + " criterion=" + to_string(crit));
        if (q.k <= 6) {
          EXPECT_EQ(q.n_kparticles, n * n * n);
          EXPECT_EQ(q.n_clusters, 1);
          EXPECT_TRUE(q.percolating);
          EXPECT_TRUE(q.percolating_slab);
          EXPECT_TRUE(q.percolating_wrap);
          EXPECT_EQ(q.wrap_rank, 3);
          for (int a = 0; a < 3; ++a) EXPECT_TRUE(q.slab_axes[a] && q.wrap_axes[a]);
          EXPECT_DOUBLE_EQ(q.P, 1.0);
          EXPECT_DOUBLE_EQ(q.P_k, 1.0);
          EXPECT_DOUBLE_EQ(q.S, 0.0);
          EXPECT_EQ(q.S_max, 0);
          EXPECT_EQ(q.largest, n * n * n);
        } else {
          EXPECT_EQ(q.n_kparticles, 0);
          EXPECT_EQ(q.n_clusters, 0);
          EXPECT_FALSE(q.percolating || q.percolating_slab || q.percolating_wrap);
          EXPECT_DOUBLE_EQ(q.P, 0.0);
          EXPECT_DOUBLE_EQ(q.P_k, 0.0);
        }
      }
    }
  }
}

// The same lattice with slabs of 0.45 d: some slabs hold no particle at all, so the slab test says
// no while the wrapping test still says yes (why the slab width is a parameter, model.md §10.13).
TEST(LatticePercolation, ThinSlabsMissALattice) {
  const Snapshot s = testing::cubic_lattice(6, 0.99);
  Analyzer an(options({4}, 0.45, Criterion::slab));
  const KResult q = an.analyze(s).kneighbour[0];
  EXPECT_FALSE(q.percolating_slab);
  EXPECT_TRUE(q.percolating_wrap);
  EXPECT_FALSE(q.percolating);
  EXPECT_DOUBLE_EQ(q.S, 216.0 * 216.0 / 216.0);  // the one cluster counts as non-percolating
}

// A straight chain along x, spacing 0.99, length Lx: percolates along x only, for k <= 2.
TEST(LatticePercolation, StraightChainAlongX) {
  Snapshot s;
  const int n = 12;
  s.L[0] = n * 0.99;
  s.L[1] = 5.0;
  s.L[2] = 6.0;
  s.le_offset = 2.5;  // the chain does not cross z: the offset must not matter
  for (int i = 0; i < n; ++i) {
    s.x.push_back((i + 0.5) * 0.99);
    s.y.push_back(2.0);
    s.z.push_back(3.0);
  }
  Analyzer an(options({0, 1, 2, 3}, 0.99, Criterion::wrap));
  const SampleResult r = an.analyze(s);
  for (const KResult& q : r.kneighbour) {
    SCOPED_TRACE("k=" + std::to_string(q.k));
    const bool member = q.k <= 2;
    EXPECT_EQ(q.n_kparticles, member ? n : 0);
    EXPECT_EQ(q.wrap_axes[0], member);
    EXPECT_EQ(q.slab_axes[0], member);
    EXPECT_FALSE(q.wrap_axes[1] || q.wrap_axes[2] || q.slab_axes[1] || q.slab_axes[2]);
    EXPECT_EQ(q.wrap_rank, member ? 1 : 0);
    EXPECT_FALSE(q.percolating);  // not in all three directions
    EXPECT_DOUBLE_EQ(q.S, member ? double(n * n) / n : 0.0);
  }
}

// A chain climbing z by Lz in 10 steps while moving x by 3: it closes across the sheared
// boundary only when the LE offset is 3, and then wraps along z (not x: it never closes in x).
Snapshot tilted_chain(double step_x, double le_offset) {
  Snapshot s;
  const int n = 10;
  const double dz = std::sqrt(0.99 * 0.99 - step_x * step_x);
  s.L[0] = 10.0;
  s.L[1] = 4.0;
  s.L[2] = n * dz;
  s.le_offset = le_offset;
  for (int i = 0; i < n; ++i) {
    double x = 5.0 + i * step_x;
    s.x.push_back(x - std::floor(x / s.L[0]) * s.L[0]);
    s.y.push_back(2.0);
    s.z.push_back((i + 0.5) * dz);
  }
  return s;
}

TEST(LatticePercolation, ChainClosesAcrossLeesEdwardsOnlyWithOffset) {
  Analyzer an(options({2}, 0.45, Criterion::wrap));
  {
    const KResult q = an.analyze(tilted_chain(0.3, 3.0)).kneighbour[0];
    EXPECT_EQ(q.n_kparticles, 10);
    EXPECT_EQ(q.n_clusters, 1);
    EXPECT_TRUE(q.wrap_axes[2]);
    EXPECT_FALSE(q.wrap_axes[0]);
    EXPECT_FALSE(q.wrap_axes[1]);
    EXPECT_EQ(q.wrap_rank, 1);
  }
  for (const double off : {0.0, 2.0, 7.0}) {  // wrong offsets: the end bond is missing
    const KResult q = an.analyze(tilted_chain(0.3, off)).kneighbour[0];
    EXPECT_EQ(q.n_kparticles, 8) << off;  // the two ends have one contact only
    EXPECT_FALSE(q.wrap_axes[0] || q.wrap_axes[1] || q.wrap_axes[2]) << off;
  }
  {
    Analyzer a1(options({1}, 0.45, Criterion::wrap));
    const KResult q = a1.analyze(tilted_chain(0.3, 0.0)).kneighbour[0];
    EXPECT_EQ(q.n_clusters, 1);
    EXPECT_FALSE(q.wrap_axes[0] || q.wrap_axes[1] || q.wrap_axes[2]);
  }
}

// The same physical chain described with offset delta and delta - Lx (the offset is only defined
// modulo Lx): moving -0.7 per step with offset 3 is the chain moving +0.3 with offset -7 = 3.
// Under the first relabelling the x image count of its loop is 0, under the other -1. The flags
// must not change: z yes, x no (winding.hpp).
TEST(LatticePercolation, WrapFlagsDoNotDependOnOffsetConvention) {
  Analyzer an(options({2}, 0.45, Criterion::wrap));
  for (const double step : {0.3, -0.7}) {
    for (const double off : {3.0, 3.0 - 10.0, 3.0 + 10.0}) {
      Snapshot s = tilted_chain(step, off);
      const KResult q = an.analyze(s).kneighbour[0];
      SCOPED_TRACE("step=" + std::to_string(step) + " offset=" + std::to_string(off));
      ASSERT_EQ(q.n_kparticles, 10);
      EXPECT_TRUE(q.wrap_axes[2]);
      EXPECT_FALSE(q.wrap_axes[0]);
      EXPECT_EQ(q.wrap_rank, 1);
    }
  }
}

// A full lattice sheared by an arbitrary offset stays one 3D network if its layers are shifted
// with the offset, as an affinely sheared lattice would be: rank 3 and all flags.
TEST(LatticePercolation, ShearedLatticeWrapsInAllDirections) {
  const int n = 6;
  Snapshot s = testing::cubic_lattice(n, 0.99);
  s.le_offset = 0.99 * 2;  // a whole number of spacings: rows line up again across z
  Analyzer an(options({6}, 0.99, Criterion::wrap));
  const KResult q = an.analyze(s).kneighbour[0];
  EXPECT_EQ(q.n_kparticles, n * n * n);
  EXPECT_TRUE(q.percolating_wrap);
  EXPECT_EQ(q.wrap_rank, 3);
  s.le_offset = 0.5;  // rows no longer meet across z: nobody keeps 6 contacts
  EXPECT_EQ(an.analyze(s).kneighbour[0].n_kparticles, n * n * (n - 2));
}

}  // namespace
}  // namespace thicken::analysis

namespace thicken::analysis {
namespace {

TEST(LatticePercolation, EmptySingleAndBadSnapshots) {
  AnalysisOptions o;
  o.kcore = true;
  Analyzer an(o);
  Snapshot s;
  s.L[0] = s.L[1] = s.L[2] = 5.0;
  const SampleResult e = an.analyze(s);
  EXPECT_EQ(e.n_particles, 0);
  for (const KResult& k : e.kneighbour) EXPECT_EQ(k.n_clusters, 0);
  s.x = {1.0};
  s.y = {1.0};
  s.z = {1.0};
  Analyzer a0(AnalysisOptions{{0}, 0.45, Criterion::wrap, false});
  const KResult one = a0.analyze(s).kneighbour[0];
  EXPECT_EQ(one.n_clusters, 1);
  EXPECT_DOUBLE_EQ(one.S, 1.0);
  s.L[2] = 0.0;
  EXPECT_THROW(an.analyze(s), std::invalid_argument);
  s.L[2] = 5.0;
  s.y.clear();
  EXPECT_THROW(an.analyze(s), std::invalid_argument);
  EXPECT_THROW(Analyzer(AnalysisOptions{{-1}, 0.45, Criterion::slab, false}), std::invalid_argument);
  EXPECT_THROW(Analyzer(AnalysisOptions{{2}, 0.0, Criterion::slab, false}), std::invalid_argument);
  EXPECT_EQ(parse_criterion("wrap"), Criterion::wrap);
  EXPECT_THROW(parse_criterion("slabs"), std::invalid_argument);
}

}  // namespace
}  // namespace thicken::analysis
