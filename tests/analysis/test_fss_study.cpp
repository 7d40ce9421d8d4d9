// The sweep side of the finite-size-scaling study (analysis/fss_study.hpp): points become one curve
// per size (ok points only, seeds of one rate combined), and R without a crossing of 1/2 is refused
// with the reason. The whole study on a synthetic sweep: tests/apps/test_fss_command.cpp.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/fss_study.hpp"

namespace thicken::analysis {
namespace {

TEST(FssStudy, PointsBecomeOneCurvePerSizeWithSeedsCombined) {
  // L = 8: rates 1, 2, 3 (rate 2 twice: two seeds); L = 16: two ok rates only (left out); one
  // failed point and one infinite value are not points at all.
  const std::vector<double> rate = {1, 2, 2, 3, 1, 2, 3, 4}, L = {8, 8, 8, 8, 16, 16, 16, 8};
  const std::vector<double> A = {0.1, 0.4, 0.6, 0.9, 0.2, 0.5, INFINITY, 0.95}, dA(8, 0.1);
  const std::vector<std::string> status = {"ok", "ok", "ok", "ok", "ok", "ok", "ok", "failed"};
  const auto curves = size_curves(rate, L, A, dA, status);
  ASSERT_EQ(curves.size(), 1u);
  const FssCurve& c = curves[0];
  EXPECT_EQ(c.L, 8);
  EXPECT_EQ(c.rho, (std::vector<double>{1, 2, 3}));
  EXPECT_DOUBLE_EQ(c.A[1], 0.5);
  // The two seeds' spread (0.1) is larger than their combined error 0.1 / sqrt(2).
  EXPECT_DOUBLE_EQ(c.dA[1], 0.1);
}

TEST(FssStudy, NoCrossingOfOneHalfIsRefusedWithTheRanges) {
  FssCurve a, b;
  a.L = 8, b.L = 16;
  a.rho = b.rho = {1, 2, 3};
  a.A = {0.2, 0.6, 0.9}, b.A = {0.0, 0.1, 0.3};
  a.dA = b.dA = {0.1, 0.1, 0.1};
  const std::string why = crossing_refusal({a, b});
  EXPECT_NE(why.find("no crossing: 1 of the 2 sizes"), std::string::npos) << why;
  EXPECT_NE(why.find("L = 16: 0 to 0.3"), std::string::npos) << why;
  b.A = {0.1, 0.5, 0.7};
  EXPECT_EQ(crossing_refusal({a, b}), "");
}

}  // namespace
}  // namespace thicken::analysis
