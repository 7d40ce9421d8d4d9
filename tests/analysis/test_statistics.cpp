// Errors of correlated series: integrated autocorrelation time, block bootstrap, blocking, and the
// run summary built on them. AR(1) series x_t = rho x_{t-1} + e_t have known answers:
// tau_int = (1 + rho) / (2 (1 - rho)), var = 1 / (1 - rho^2), SE(mean) = sqrt(2 tau_int var / n).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "analysis/autocorrelation.hpp"
#include "analysis/blocking.hpp"
#include "analysis/bootstrap.hpp"
#include "analysis/run_summary.hpp"

namespace thicken::analysis {
namespace {

std::vector<double> ar1(std::size_t n, double rho, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g;
  std::vector<double> x(n);
  double v = g(rng) / std::sqrt(1 - rho * rho);  // start in the stationary state
  for (auto& e : x) {
    e = v;
    v = rho * v + g(rng);
  }
  return x;
}

double ar1_se(std::size_t n, double rho) {
  const double tau = (1 + rho) / (2 * (1 - rho));
  return std::sqrt(2 * tau / (1 - rho * rho) / double(n));
}

TEST(Statistics, IntegratedAutocorrelationTimeOfAr1) {
  double mean_tau = 0;
  for (int s = 0; s < 10; ++s) mean_tau += integrated_autocorrelation_time(ar1(20000, 0.8, s)) / 10;
  EXPECT_NEAR(mean_tau, 4.5, 0.1 * 4.5);
  EXPECT_DOUBLE_EQ(integrated_autocorrelation_time(std::vector<double>(50, 3.0)), 0.5);
}

// Averaged over 20 series so that the comparison is tight (about 2 % scatter).
TEST(Statistics, BlockBootstrapErrorOfAr1Mean) {
  const std::size_t n = 5000;
  const double rho = 0.8;
  double mean_err = 0, mean_naive = 0;
  for (int s = 0; s < 20; ++s) {
    const auto x = ar1(n, rho, 100 + s);
    const BootstrapResult b = block_bootstrap_mean(x);
    EXPECT_GE(b.block, 30);  // ~ 10 tau_int
    EXPECT_FALSE(b.block_capped);
    // The bootstrap itself, before the split-half drift check (drift.hpp), which fires on one of
    // these 20 stationary series (its 1 % false alarms) and would dominate a mean of 20.
    mean_err += b.stationary_error / 20;
    BootstrapOptions iid;
    iid.block = 1;
    mean_naive += block_bootstrap_mean(x, iid).stationary_error / 20;
  }
  EXPECT_NEAR(mean_err / ar1_se(n, rho), 1.0, 0.10);
  // blocks of one sample ignore the correlation: too small by sqrt(2 tau_int) = 3
  EXPECT_NEAR(mean_naive / ar1_se(n, rho), 1.0 / 3.0, 0.05);
}

TEST(Statistics, BootstrapIsDeterministicAndExactOnConstants) {
  const auto x = ar1(1000, 0.5, 9);
  EXPECT_EQ(block_bootstrap_mean(x).error, block_bootstrap_mean(x).error);
  BootstrapOptions other;
  other.seed = 1;
  EXPECT_NE(block_bootstrap_mean(x).error, block_bootstrap_mean(x, other).error);
  const BootstrapResult c = block_bootstrap_mean(std::vector<double>(100, 1.0));
  EXPECT_DOUBLE_EQ(c.mean, 1.0);
  EXPECT_NEAR(c.error, 0.0, 1e-15);
  // iid data: sigma / sqrt(n)
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g(0, 2.0);
  std::vector<double> w(40000);
  for (auto& v : w) v = g(rng);
  EXPECT_NEAR(block_bootstrap_mean(w).error, 2.0 / 200.0, 0.1 * 2.0 / 200.0);
}

TEST(Statistics, BlockingErrorOfAr1Mean) {
  const std::size_t n = 1 << 15;
  const double rho = 0.9;
  double mean_err = 0;
  int converged = 0;
  for (int s = 0; s < 20; ++s) {
    const BlockingResult b = blocking_standard_error(ar1(n, rho, 200 + s));
    mean_err += b.error / 20;
    converged += b.converged;
    EXPECT_EQ(b.levels.size(), 15u);
    EXPECT_GT(b.level, 2);  // not the naive level: the series is correlated
  }
  EXPECT_EQ(converged, 20);
  EXPECT_NEAR(mean_err / ar1_se(n, rho), 1.0, 0.10);
  // uncorrelated data: the first level already passes
  std::mt19937_64 rng(5);
  std::normal_distribution<double> g;
  std::vector<double> w(1 << 14);
  for (auto& v : w) v = g(rng);
  const BlockingResult b = blocking_standard_error(w);
  EXPECT_TRUE(b.converged);
  EXPECT_LE(b.level, 1);
  EXPECT_NEAR(b.error, 1.0 / 128.0, 0.1 / 128.0);
}

SampleResult sample(double strain, bool perc, double P, double S, std::int64_t smax) {
  SampleResult s;
  s.strain = strain;
  KResult k;
  k.k = 4;
  k.percolating = k.percolating_slab = perc;
  k.P = P;
  k.S = S;
  k.S_max = smax;
  s.kneighbour.push_back(k);
  return s;
}

TEST(Statistics, RunSummaryAveragesAfterStrainMin) {
  std::vector<SampleResult> samples;
  // strain 0..40 by 0.1, percolating in alternate 2-strain stretches after 10; a junk value
  // before 10 that must not count
  for (int i = 0; i <= 400; ++i) {
    const double g = 0.1 * i;
    const bool perc = g > 10 && int(g / 2) % 2 == 0;
    samples.push_back(sample(g, perc, perc ? 0.5 : 0.0, g > 10 ? 2.0 : 1e6, 7));
  }
  std::reverse(samples.begin(), samples.end());  // order must not matter
  SummaryOptions o;
  o.strain_min = 10.0;
  const RunSummary r = summarize(samples, o);
  ASSERT_EQ(r.kneighbour.size(), 1u);
  const KSummary& k = r.kneighbour[0];
  EXPECT_EQ(r.n_samples, 300);
  int n_perc = 0;
  for (const auto& s : samples) n_perc += s.strain > 10 && s.kneighbour[0].percolating;
  EXPECT_DOUBLE_EQ(k.R.mean, n_perc / 300.0);
  EXPECT_DOUBLE_EQ(k.S.mean, 2.0);
  EXPECT_DOUBLE_EQ(k.S_max.mean, 7.0);
  EXPECT_NEAR(k.P.mean, 0.5 * n_perc / 300.0, 1e-12);
  EXPECT_GT(k.R.error, 0.05);  // 7 switching stretches: R is uncertain, not 1/sqrt(300)
  EXPECT_NEAR(k.S.error, 0.0, 1e-12);
  EXPECT_EQ(k.k, 4);
  EXPECT_TRUE(r.kcore.empty());
  o.block_strain = 2.5;
  EXPECT_EQ(summarize(samples, o).kneighbour[0].R.block, 25);
}

}  // namespace
}  // namespace thicken::analysis
