// Known-answer test of the whole percolation chain (model.md §10 item 14): random site percolation
// on a simple cubic lattice, p_c = 0.3116. The spanning probability R_L(p) (one cluster percolating
// along x, y and z) steepens with L and the curves of different L cross near p_c.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "analysis/analyzer.hpp"
#include "fixtures.hpp"

namespace thicken::analysis {
namespace {

using testing::Curve;
using testing::spanning_curve;

// p where a - b changes sign from negative to positive, by linear interpolation; -1 if none.
double crossing(const std::vector<double>& p, const std::vector<double>& a, const std::vector<double>& b) {
  for (std::size_t q = 0; q + 1 < p.size(); ++q) {
    const double d0 = a[q] - b[q], d1 = a[q + 1] - b[q + 1];
    if (d0 <= 0 && d1 > 0) return p[q] + (p[q + 1] - p[q]) * (-d0) / (d1 - d0);
  }
  return -1.0;
}

TEST(SitePercolation, SpanningCurvesCrossNearCriticalPoint) {
  std::vector<double> ps;
  for (double p = 0.25; p < 0.3801; p += 0.01) ps.push_back(p);
  const Curve c8 = spanning_curve(8, 1200, ps, 1);
  const Curve c16 = spanning_curve(16, 600, ps, 2);
  const Curve c32 = spanning_curve(32, 200, ps, 3);
  for (std::size_t q = 0; q < ps.size(); ++q)
    std::printf("p=%.2f  R_wrap L=8 %.3f L=16 %.3f L=32 %.3f   R_slab L=8 %.3f L=16 %.3f L=32 %.3f\n", ps[q],
                c8.wrap[q], c16.wrap[q], c32.wrap[q], c8.slab[q], c16.slab[q], c32.slab[q]);
  // far from p_c the largest box is decided
  EXPECT_LT(c32.wrap.front(), 0.05);
  EXPECT_GT(c32.wrap.back(), 0.95);
  const double x_wrap = crossing(ps, c32.wrap, c16.wrap);
  const double x_wrap_small = crossing(ps, c16.wrap, c8.wrap);
  const double x_slab = crossing(ps, c32.slab, c16.slab);
  std::printf("crossings: wrap 16/32 %.4f, wrap 8/16 %.4f, slab 16/32 %.4f\n", x_wrap, x_wrap_small, x_slab);
  EXPECT_NEAR(x_wrap, 0.3116, 0.02);
  EXPECT_NEAR(x_wrap_small, 0.3116, 0.03);
  EXPECT_NEAR(x_slab, 0.3116, 0.02);
}

}  // namespace
}  // namespace thicken::analysis
