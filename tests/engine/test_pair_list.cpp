// The cell-list Verlet list against an O(N^2) minimum-image search under Lees-Edwards offsets, and
// the carry-over of the tangential springs by tag through a rebuild that reorders the particles.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include "engine/lees_edwards.hpp"
#include "engine/pair_list.hpp"
#include "engine/particles.hpp"

namespace {

using thicken::Box;
using thicken::PairList;
using thicken::PairListBuilder;
using thicken::Particles;

Particles random_particles(std::size_t n, const Box& box, std::uint64_t seed) {
  Particles p;
  p.resize(n);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (std::size_t i = 0; i < n; ++i)
    p.x[i] = u(rng) * box.L[0], p.y[i] = u(rng) * box.L[1], p.z[i] = u(rng) * box.L[2];
  return p;
}

// Unordered pairs of tags within r_list, by brute force over all pairs.
std::set<std::pair<int, int>> brute_pairs(const Particles& p, const Box& box, double r_list) {
  std::set<std::pair<int, int>> out;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i], dz = p.z[j] - p.z[i];
      box.minimum_image(dx, dy, dz);
      if (dx * dx + dy * dy + dz * dz < r_list * r_list)
        out.insert({std::min(p.tag[i], p.tag[j]), std::max(p.tag[i], p.tag[j])});
    }
  return out;
}

// The listed pairs as unordered tag pairs; checks that each row is sorted and that a pair's second
// particle comes later, except across the z boundary (cell layers of height box.L[2] / nz), where
// the top layer lists the pairs with the bottom one.
std::set<std::pair<int, int>> listed_pairs(const Particles& p, const PairList& list, const Box& box, int nz) {
  std::set<std::pair<int, int>> out;
  const auto layer = [&](std::int32_t k) { return std::min(nz - 1, static_cast<int>(p.z[k] / (box.L[2] / nz))); };
  for (std::size_t i = 0; i + 1 < list.row.size(); ++i) {
    for (std::int32_t q = list.row[i]; q < list.row[i + 1]; ++q) {
      const std::int32_t j = list.col[q];
      const int li = layer(static_cast<std::int32_t>(i)), lj = layer(j);
      EXPECT_EQ(j < static_cast<std::int32_t>(i), li == nz - 1 && lj == 0)
          << "half list: the second particle comes later, but across the z boundary the top layer lists";
      EXPECT_FALSE(li == 0 && lj == nz - 1) << "the bottom layer lists no pair with the top one";
      if (q > list.row[i]) {
        EXPECT_GT(j, list.col[q - 1]) << "rows are sorted and hold each pair once";
      }
      out.insert({std::min(p.tag[i], p.tag[j]), std::max(p.tag[i], p.tag[j])});
    }
  }
  return out;
}

TEST(PairList, CellListEqualsBruteForceForAnyLeesEdwardsOffset) {
  Box box;
  box.set_lengths(9.1, 7.3, 8.2);  // 6 x 5 x 5 cells of r_list: unequal sides, x wraps partly
  const double r_list = 1.4;
  Particles p = random_particles(700, box, 7);
  PairListBuilder builder;
  PairList list;
  for (double strain : {0.0, 0.13, 0.5, 0.777, 1.0, 1.101}) {
    box.set_strain(strain);
    builder.rebuild(p, box, r_list, strain, list);
    const auto expected = brute_pairs(p, box, r_list);
    ASSERT_GT(expected.size(), 1000u);
    EXPECT_EQ(listed_pairs(p, list, box, 5), expected) << "strain " << strain << ", offset " << box.offset;
  }
}

TEST(PairList, RowsAtBothEndsOfTheOrderHoldTheirShareOfPairs) {
  // Threads split the rows by their pairs: if the bottom layer of cells listed its pairs with both
  // neighbouring layers and the top one with neither (j > i throughout), a split by pairs would
  // give the threads unequal numbers of particles. Each layer lists half its own pairs and those
  // with the layer above, so with uniform particles each holds 1/nz of the pairs, within noise.
  Box box;
  box.set_lengths(8.0, 8.0, 8.0);
  const double r_list = 1.6;  // 5 layers of cells
  Particles p = random_particles(4000, box, 11);
  PairListBuilder builder;
  PairList list;
  builder.rebuild(p, box, r_list, 0.0, list);
  std::vector<double> per_layer(5, 0.0);
  for (std::size_t i = 0; i < p.size(); ++i)
    per_layer[std::min(4, static_cast<int>(p.z[i] / 1.6))] += list.row[i + 1] - list.row[i];
  for (int l = 0; l < 5; ++l) EXPECT_NEAR(per_layer[l] / static_cast<double>(list.pairs()), 0.2, 0.02) << "layer " << l;
}

TEST(PairList, NoiseKeysNameEachPairByItsTagsAfterEveryRebuild) {
  // The pair noise must not depend on the storage order: each pair's key is its two tags, lower
  // first, and the flip says whether i holds the higher one; both must follow a reordering rebuild.
  Box box;
  box.set_lengths(8.0, 8.0, 8.0);
  const double r_list = 1.4;
  Particles p = random_particles(500, box, 17);
  PairListBuilder builder;
  PairList list;
  for (double strain : {0.0, 0.4}) {
    box.set_strain(strain);
    builder.rebuild(p, box, r_list, strain, list);
    ASSERT_EQ(list.noise_key.size(), list.pairs());
    ASSERT_EQ(list.noise_flip.size(), list.pairs());
    std::size_t flipped = 0;
    for (std::size_t i = 0; i + 1 < list.row.size(); ++i)
      for (std::int32_t q = list.row[i]; q < list.row[i + 1]; ++q) {
        const std::uint64_t ti = static_cast<std::uint64_t>(p.tag[i]),
                            tj = static_cast<std::uint64_t>(p.tag[list.col[q]]);
        ASSERT_EQ(list.noise_key[q], std::min(ti, tj) << 32 | std::max(ti, tj)) << "pair " << q;
        ASSERT_EQ(list.noise_flip[q], ti > tj ? 1 : 0) << "pair " << q;
        flipped += list.noise_flip[q];
      }
    EXPECT_GT(flipped, list.pairs() / 4) << "the cell order mixes the tags";  // both orientations occur
    EXPECT_LT(flipped, 3 * list.pairs() / 4);
  }
}

TEST(PairList, SpringsFollowTheirPairsThroughAReorderingRebuild) {
  Box box;
  box.set_lengths(8.0, 8.0, 8.0);
  box.set_strain(0.3);
  const double r_list = 1.4;
  Particles p = random_particles(500, box, 11);
  PairListBuilder builder;
  PairList list;
  builder.rebuild(p, box, r_list, 0.3, list);
  // A spring on every third pair, oriented from the lower tag to the higher: h = (lo, hi, lo + hi) / 1000.
  std::set<std::pair<int, int>> sprung;
  for (std::size_t i = 0; i + 1 < list.row.size(); ++i)
    for (std::int32_t q = list.row[i]; q < list.row[i + 1]; q += 3) {
      const int ti = p.tag[i], tj = p.tag[list.col[q]];
      const int lo = std::min(ti, tj), hi = std::max(ti, tj);
      const double sgn = ti < tj ? 1.0 : -1.0;  // the list stores j's contact point relative to i's
      list.hx[q] = sgn * lo / 1000.0, list.hy[q] = sgn * hi / 1000.0, list.hz[q] = sgn * (lo + hi) / 1000.0;
      sprung.insert({lo, hi});
    }
  ASSERT_GT(sprung.size(), 300u);
  // Move every particle a little so that the cell order changes, then rebuild.
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.x[i] = std::fmod(p.x[i] + u(rng) + box.L[0], box.L[0]);
    p.y[i] = std::fmod(p.y[i] + u(rng) + box.L[1], box.L[1]);
  }
  builder.rebuild(p, box, r_list, 0.3, list);
  std::size_t carried = 0;
  for (std::size_t i = 0; i + 1 < list.row.size(); ++i)
    for (std::int32_t q = list.row[i]; q < list.row[i + 1]; ++q) {
      const int ti = p.tag[i], tj = p.tag[list.col[q]];
      const int lo = std::min(ti, tj), hi = std::max(ti, tj);
      const double sgn = ti < tj ? 1.0 : -1.0;
      if (sprung.count({lo, hi})) {
        ++carried;
        EXPECT_EQ(list.hx[q], sgn * lo / 1000.0);
        EXPECT_EQ(list.hy[q], sgn * hi / 1000.0);
        EXPECT_EQ(list.hz[q], sgn * (lo + hi) / 1000.0);
        EXPECT_EQ(list.spring[q], 1);
      } else {
        EXPECT_EQ(list.hx[q], 0.0);
        EXPECT_EQ(list.hy[q], 0.0);
        EXPECT_EQ(list.hz[q], 0.0);
      }
    }
  EXPECT_GT(carried, sprung.size() * 9 / 10);  // pairs that moved out of r_list lose their spring
}

}  // namespace
