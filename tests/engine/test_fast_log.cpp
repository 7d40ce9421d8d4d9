// The branch-free logarithm of the lubrication pass against std::log: within 2 ulp over the range the
// pass uses (xi in [delta, 1)) and far beyond it, exact at 1, the clamp below DBL_MIN.
#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <random>

#include "engine/fast_log.hpp"

using thicken::log_branch_free;

namespace {
double ulp_error(double got, double want) {
  const double ulp = std::nextafter(std::abs(want), INFINITY) - std::abs(want);
  return std::abs(got - want) / ulp;
}
}  // namespace

TEST(FastLog, WithinTwoUlpOfStdLog) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> expo(-700, 700), gap(1e-6, 1.0);
  double worst = 0;
  for (int k = 0; k < 2000000; ++k) {
    const double x = (k & 1) ? std::exp(expo(rng)) : gap(rng);
    const double want = std::log(x);
    if (want == 0) continue;
    worst = std::max(worst, ulp_error(log_branch_free(x), want));
  }
  EXPECT_LE(worst, 2.0);
}

TEST(FastLog, SpecialPoints) {
  EXPECT_EQ(log_branch_free(1.0), 0.0);
  for (double x : {0.5, 2.0, 1e-3, 0.501, std::nextafter(1.0, 0.0), 1.4142135623730951, DBL_MIN, DBL_MAX})
    EXPECT_LE(ulp_error(log_branch_free(x), std::log(x)), 2.0) << x;
  EXPECT_EQ(log_branch_free(DBL_MIN / 8), log_branch_free(DBL_MIN));  // clamped, finite
}
