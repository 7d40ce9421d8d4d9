// The pass's vector data movement (row_expand.hpp, pair_compact.hpp) against plain loops, on
// random chunks: tails shorter than a vector, empty and full blocks, rows with gaps of >= 8.
#include <gtest/gtest.h>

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

TEST(PairCompact, KeepsExactlyThePairsInsideTheCutoffInOrder) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0, 2);
  const double cut2 = 1.0;
  for (int count : {0, 1, 5, 8, 16, 17, 64, 333}) {
    std::vector<double> r2(count + 8), v(count + 8);
    std::vector<std::int32_t> id(count + 8);
    for (int k = 0; k < count; ++k) {
      r2[k] = u(rng), v[k] = u(rng), id[k] = static_cast<std::int32_t>(rng() % 1000);
      if (k % 13 == 0) r2[k] = cut2;  // on the cutoff: outside (r2 < cut2 is strict)
    }
    std::vector<double> cr2(count + 8), cv(count + 8);
    std::vector<std::int32_t> cid(count + 8), ck(count + 8), before(count / 8 + 2);
    std::vector<std::uint8_t> mask(count / 8 + 2);
    const std::int32_t kept = compact_in_cutoff<2, 1>(r2.data(), cut2, count, {r2.data(), v.data()},
                                                      {cr2.data(), cv.data()}, {id.data()}, {cid.data()},
                                                      ck.data(), before.data(), mask.data());
    std::int32_t m = 0;
    for (int k = 0; k <= count; ++k) {
      ASSERT_EQ(kept_before(before.data(), mask.data(), k), m) << "count " << count << " k " << k;
      if (k == count) break;
      if (r2[k] < cut2) {
        ASSERT_EQ(ck[m], k);
        ASSERT_EQ(cr2[m], r2[k]);
        ASSERT_EQ(cv[m], v[k]);
        ASSERT_EQ(cid[m], id[k]);
        ++m;
      }
    }
    EXPECT_EQ(kept, m);
  }
}
