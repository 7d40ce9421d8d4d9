// The percolation targets of a run (run/percolation_target.hpp) on synthetic analysis results:
// the binomial floor of a saturated R, a telegraph R whose error is reached only with enough
// switching, and a saturated R that stops once the network has enough independent snapshots.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "run/percolation_target.hpp"

namespace thicken::run {
namespace {

TEST(PercolationTarget, TheBinomialFloorOfASaturatedRFallsAsOneOverNEff) {
  // Symmetric in R and 1 - R, and about 0.5 / sqrt(n) at R = 1/2.
  for (double n : {5.0, 20.0, 100.0}) {
    EXPECT_NEAR(binomial_floor(0, n), binomial_floor(1, n), 1e-15);
    EXPECT_NEAR(binomial_floor(0.5, n), 0.5 / std::sqrt(n), 0.5 / std::sqrt(n) * 0.01);
  }
  // A saturated R: 1/sqrt(2) / n to leading order.
  EXPECT_NEAR(binomial_floor(1, 100) * 100, std::sqrt(0.5), 0.01);
  EXPECT_GT(binomial_floor(1, 10), binomial_floor(1, 40));
  EXPECT_EQ(binomial_floor(1, 0), 0.5);  // nothing known
}

// n samples one strain step apart: R_4 a telegraph signal that switches with probability `flip`
// per sample (mean 1/2), the mean degree an AR(1) with the same correlation time, S about 10.
std::vector<analysis::SampleResult> telegraph(int n, double flip, bool saturated, std::uint64_t seed) {
  std::mt19937_64 g(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::normal_distribution<double> z(0, 1);
  std::vector<analysis::SampleResult> out;
  bool on = true;
  double d = 0;
  const double a = 1 - 2 * flip;
  for (int i = 0; i < n; ++i) {
    if (!saturated && u(g) < flip) on = !on;
    d = a * d + std::sqrt(1 - a * a) * z(g);
    analysis::SampleResult s;
    s.strain = 0.01 * (i + 1);
    s.mean_degree = 3 + 0.1 * d;
    analysis::KResult k;
    k.k = 4;
    k.percolating = on;
    k.P = on ? 0.3 + 0.01 * z(g) : 0.0;
    k.S = 10 + z(g);
    s.kneighbour.push_back(k);
    out.push_back(s);
  }
  return out;
}

RunParams targets(double R, double P, double S) {
  RunParams r;
  r.strain_min = 0.0;
  r.target_R_error = R, r.target_P_error = P, r.target_S_error = S;
  return r;
}

TEST(PercolationTarget, ATelegraphRMeetsALooseTargetAndNotATightOne) {
  const auto s = telegraph(4000, 0.02, false, 7);  // tau_int about 25 samples: n_eff about 80
  const PercolationCheck loose = check_percolation(s, targets(0.15, 0, 0), false);
  EXPECT_TRUE(loose.asked);
  EXPECT_NEAR(loose.R, 0.5, 0.2);
  // The error of a telegraph mean with n_eff ~ 80 is about 0.5 / sqrt(80) = 0.06.
  EXPECT_GT(loose.R_error, 0.03);
  EXPECT_LT(loose.R_error, 0.12);
  EXPECT_TRUE(loose.met) << loose.why;
  const PercolationCheck tight = check_percolation(s, targets(0.01, 0, 0), false);
  EXPECT_FALSE(tight.met);
  EXPECT_NE(tight.why.find("R_4"), std::string::npos) << tight.why;
  // Every target asked must hold: a met R with a P too tight is not met, and names P.
  const PercolationCheck both = check_percolation(s, targets(0.15, 1e-4, 0), false);
  EXPECT_FALSE(both.met);
  EXPECT_NE(both.why.find("P_4"), std::string::npos) << both.why;
  EXPECT_EQ(both.why.find("R_4"), std::string::npos) << both.why;
}

TEST(PercolationTarget, ASaturatedRIsKnownOnlyToItsBinomialFloor) {
  const auto few = telegraph(200, 0.05, true, 3);  // R = 1 throughout, n_eff about 10
  const PercolationCheck c = check_percolation(few, targets(0.01, 0, 0), false);
  EXPECT_EQ(c.R, 1.0);
  EXPECT_NEAR(c.R_error, binomial_floor(1, c.n_eff), 1e-12);
  EXPECT_GT(c.R_error, 0.01);
  EXPECT_FALSE(c.met) << "a saturated R was taken as exact";
  const auto many = telegraph(8000, 0.05, true, 3);  // n_eff about 400: floor about 0.002
  EXPECT_TRUE(check_percolation(many, targets(0.01, 0, 0.05), false).met);
}

TEST(PercolationTarget, NoTargetAskedIsNeverMet) {
  const PercolationCheck c = check_percolation(telegraph(100, 0.05, false, 1), targets(0, 0, 0), false);
  EXPECT_FALSE(c.asked);
  EXPECT_FALSE(c.met);
}

}  // namespace
}  // namespace thicken::run
