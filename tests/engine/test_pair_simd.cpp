// The pass's vector data movement (row_expand.hpp, pair_compact.hpp) against plain loops, on
// random chunks: tails shorter than a vector, empty and full blocks, rows with gaps of >= 8.
#include <gtest/gtest.h>

#include <limits>
#include <random>
#include <vector>

#include "engine/pair_compact.hpp"
#include "engine/row_expand.hpp"

using namespace thicken;

namespace {
// Non-decreasing rows in [0, n): runs of 1-5 pairs per row, now and then a jump of up to 20 rows.
std::vector<std::int32_t> sorted_rows(std::mt19937& rng, int count, int n) {
  std::vector<std::int32_t> rows;
  std::int32_t r = 0;
  while (static_cast<int>(rows.size()) < count) {
    const int run = 1 + static_cast<int>(rng() % 5);
    for (int k = 0; k < run && static_cast<int>(rows.size()) < count; ++k) rows.push_back(r);
    r = std::min(n - 1, r + 1 + (rng() % 6 == 0 ? static_cast<int>(rng() % 20) : 0));
  }
  return rows;
}
}  // namespace

TEST(RowExpand, CopiesEachPairsRowValueOnEveryPath) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int count : {0, 1, 7, 8, 9, 63, 64, 200}) {
    const int n = 80;
    std::vector<double> a(n), b(n);
    for (int i = 0; i < n; ++i) a[i] = u(rng), b[i] = u(rng);
    const std::vector<std::int32_t> rows = sorted_rows(rng, count, n);
    std::vector<double> oa(count + 8, 99.0), ob(count + 8, 99.0);
    expand_rows<2>({a.data(), b.data()}, rows.data(), count, n, {oa.data(), ob.data()});
    for (int m = 0; m < count; ++m) {
      ASSERT_EQ(oa[m], a[rows[m]]) << "count " << count << " pair " << m;
      ASSERT_EQ(ob[m], b[rows[m]]) << "count " << count << " pair " << m;
    }
  }
}

TEST(RowExpand, ReadsNothingPastTheLastParticle) {
  // Rows at the very end of the arrays: the contiguous load is masked, so values are still exact
  // (and the address sanitizer or a page boundary would catch an over-read).
  const int n = 5;
  std::vector<double> a = {1, 2, 3, 4, 5};
  const std::vector<std::int32_t> rows = {3, 3, 4, 4, 4};
  std::vector<double> out(16, 0.0);
  expand_rows<1>({a.data()}, rows.data(), 5, n, {out.data()});
  EXPECT_EQ(out[0], 4.0);
  EXPECT_EQ(out[4], 5.0);
}

TEST(PairCompact, PicksExactlyThePositiveValuesInOrder) {
  // The contact pick: overlaps > 0. Zero (the contact's edge), -0.0 and NaN are not contacts.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int count : {0, 1, 5, 7, 8, 9, 16, 17, 64, 333}) {
    std::vector<double> v(count + 8, 1.0);  // past count: positive, must not be picked
    for (int m = 0; m < count; ++m) {
      v[m] = u(rng);
      if (m % 11 == 3) v[m] = 0.0;
      if (m % 17 == 5) v[m] = -0.0;
      if (m % 23 == 7) v[m] = std::numeric_limits<double>::quiet_NaN();
    }
    std::vector<std::int32_t> out(count + 8, -1), expected;
    for (int m = 0; m < count; ++m)
      if (v[m] > 0) expected.push_back(m);
    const std::int32_t picked = indices_of_positive(v.data(), count, out.data());
    ASSERT_EQ(picked, static_cast<std::int32_t>(expected.size())) << "count " << count;
    for (std::int32_t t = 0; t < picked; ++t) ASSERT_EQ(out[t], expected[t]) << "count " << count << " t " << t;
  }
}
