// Runs of one point combined (analysis/repeats.hpp): the weighted mean where the runs agree, the
// spread where they do not, and errors of 0 (R_k = 0 at every snapshot) without infinite weights.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "analysis/repeats.hpp"

namespace thicken::analysis {
namespace {

TEST(Repeats, TwoAgreeingRunsGiveTheirWeightedMean) {
  // weights 1/1 and 1/4: mean (10 + 11/4) / (5/4) = 10.2, error sqrt(1 / (5/4)) = 0.894; the
  // spread |10 - 11| / 2 = 0.5 is smaller
  const std::vector<double> v = {10, 11}, e = {1, 2};
  const Estimate c = combine_repeats(v, e);
  EXPECT_EQ(c.n, 2);
  EXPECT_DOUBLE_EQ(c.mean, 10.2);
  EXPECT_DOUBLE_EQ(c.error, std::sqrt(0.8));
  EXPECT_NE(c.method.find("weighted mean of 2 runs, error propagated"), std::string::npos) << c.method;
}

TEST(Repeats, RunsThatDisagreeBeyondTheirErrorsGetTheSpread) {
  // each 0.1 sharp, 10 apart: the propagated 0.1/sqrt(2) would claim a sharp point; sd/sqrt(n) of
  // {0, 10} is 5
  const std::vector<double> v = {0, 10}, e = {0.1, 0.1};
  const Estimate c = combine_repeats(v, e);
  EXPECT_DOUBLE_EQ(c.mean, 5.0);
  EXPECT_DOUBLE_EQ(c.error, 5.0);
  EXPECT_NE(c.method.find("spread"), std::string::npos) << c.method;
}

TEST(Repeats, ErrorsOfZeroGiveThePlainMean) {
  // every run R = 0 or 1 throughout: the plain mean, its error the spread sd/sqrt(3) of {0, 0, 1}
  const std::vector<double> v = {0, 0, 1}, zero = {0, 0, 0};
  const Estimate all = combine_repeats(v, zero);
  EXPECT_DOUBLE_EQ(all.mean, 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(all.error, std::sqrt((2 * (1.0 / 9) + 4.0 / 9) / 2 / 3));
  EXPECT_NE(all.method.find("plain mean"), std::string::npos) << all.method;
  // all equal and exact: 0 +- 0, not a nan
  const std::vector<double> same = {0, 0};
  const Estimate exact = combine_repeats(same, std::vector<double>{0, 0});
  EXPECT_EQ(exact.mean, 0.0);
  EXPECT_EQ(exact.error, 0.0);
  // one error of 0 among others: still the plain mean (no infinite weight), error at least the
  // plain mean's propagated sqrt(0^2 + 0.3^2) / 2
  const Estimate some = combine_repeats(std::vector<double>{0.5, 0.5}, std::vector<double>{0, 0.3});
  EXPECT_DOUBLE_EQ(some.mean, 0.5);
  EXPECT_DOUBLE_EQ(some.error, 0.15);
}

TEST(Repeats, OneRunIsItselfAndUnusableRunsAreLeftOut) {
  const Estimate one = combine_repeats(std::vector<double>{3.5}, std::vector<double>{0.7});
  EXPECT_EQ(one.n, 1);
  EXPECT_EQ(one.mean, 3.5);
  EXPECT_EQ(one.error, 0.7);
  // a run without a figure (nan) does not count
  const Estimate left = combine_repeats(std::vector<double>{3.5, NAN, 1.0}, std::vector<double>{0.7, 0.1, INFINITY});
  EXPECT_EQ(left.n, 1);
  EXPECT_EQ(left.mean, 3.5);
  const Estimate none = combine_repeats(std::vector<double>{}, std::vector<double>{});
  EXPECT_EQ(none.n, 0);
  EXPECT_TRUE(std::isnan(none.mean));
  EXPECT_THROW(combine_repeats(std::vector<double>{1, 2}, std::vector<double>{1}), std::invalid_argument);
}

}  // namespace
}  // namespace thicken::analysis
