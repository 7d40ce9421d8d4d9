// Coverage of the errors of means of correlated series (analysis/mean_error.hpp, bootstrap.hpp):
// many independent replicas of a series with a known variance of the mean V, each with its mean m_i
// and reported error e_i. Two checks:
//   (a) <e^2> over replicas equals V: the reported variance is right on average;
//   (b) chi^2/R = (1/R) sum_i ((m_i - mu)/e_i)^2 lies in the 95 % range of chi^2 with R degrees of
//       freedom over R: the errors describe the scatter of the means replica by replica.
// and (c) the naive error sd/sqrt(n) fails both, so that the checks can fail at all.
// Series: AR(1) x_t = rho x_{t-1} + e_t (unit innovations) and a symmetric telegraph signal (+-1,
// flipping with probability p per sample: correlation (1 - 2p)^t). Both have
// V = gamma_0 / n [ (1 + r)/(1 - r) - 2 r (1 - r^n) / (n (1 - r)^2) ]  (exact for finite n)
// with r = rho, gamma_0 = 1/(1 - rho^2), or r = 1 - 2p, gamma_0 = 1. Seeds are fixed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <random>
#include <vector>

#include "analysis/bootstrap.hpp"
#include "analysis/drift.hpp"
#include "analysis/mean_error.hpp"

namespace thicken::analysis {
namespace {

std::vector<double> ar1(std::size_t n, double rho, std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  std::vector<double> x(n);
  double v = g(rng) / std::sqrt(1 - rho * rho);  // stationary start
  for (auto& e : x) {
    e = v;
    v = rho * v + g(rng);
  }
  return x;
}

std::vector<double> telegraph(std::size_t n, double flip, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u;
  std::vector<double> x(n);
  double v = u(rng) < 0.5 ? -1.0 : 1.0;  // stationary start
  for (auto& e : x) {
    e = v;
    if (u(rng) < flip) v = -v;
  }
  return x;
}

double variance_of_mean(std::size_t n, double r, double gamma0) {
  const double dn = double(n);
  return gamma0 / dn * ((1 + r) / (1 - r) - 2 * r * (1 - std::pow(r, dn)) / (dn * (1 - r) * (1 - r)));
}

// chi^2 quantile by Wilson-Hilferty: within 0.1 % of the exact one for df >= 100.
double chi2_quantile(double df, double z) {
  const double t = 1 - 2 / (9 * df) + z * std::sqrt(2 / (9 * df));
  return df * t * t * t;
}
constexpr double kZ975 = 1.959963984540054;

struct Coverage {
  double V = 0;                     // true variance of the mean
  double s1 = 0, s2 = 0, chi2 = 0;  // sums of e^2, e^4, ((m - mu)/e)^2
  double window = 0;                // sum of (2W + 1)/n: the size of Wolff's correction
  int replicas = 0, not_converged = 0;
  void add(double mean, double error, double w = 0, bool converged = true) {
    const double e2 = error * error;
    s1 += e2, s2 += e2 * e2, chi2 += mean * mean / e2, window += w;
    ++replicas, not_converged += !converged;
  }
  double ratio() const { return s1 / replicas / V; }  // <e^2> / V
  // standard error of ratio() from the scatter of e^2 over replicas
  double ratio_error() const {
    const double m = s1 / replicas;
    return std::sqrt((s2 / replicas - m * m) / replicas) / V;
  }
  double chi2_per_dof() const { return chi2 / replicas; }
  double chi2_low() const { return chi2_quantile(replicas, -kZ975) / replicas; }
  double chi2_high() const { return chi2_quantile(replicas, kZ975) / replicas; }
  double wolff() const { return window / replicas; }
};

std::string describe(const Coverage& c) {
  return "<e^2>/V " + std::to_string(c.ratio()) + " +- " + std::to_string(c.ratio_error()) + ", chi^2/R " +
         std::to_string(c.chi2_per_dof()) + " (95 % range " + std::to_string(c.chi2_low()) + " - " +
         std::to_string(c.chi2_high()) + "), <(2W+1)/n> " + std::to_string(c.wolff());
}

struct Runs {
  Coverage est, naive, boot;
};

// R replicas of make(rng), each with estimate_mean, the naive error and (if asked) the bootstrap.
Runs cover(int R, double V, const std::function<std::vector<double>(std::mt19937_64&)>& make, bool bootstrap,
           std::uint64_t seed) {
  Runs r;
  r.est.V = r.naive.V = r.boot.V = V;
  std::mt19937_64 rng(seed);
  for (int i = 0; i < R; ++i) {
    const std::vector<double> x = make(rng);
    const double n = double(x.size());
    const MeanEstimate e = estimate_mean(x);
    r.est.add(e.mean, e.error, (2.0 * double(e.block) + 1.0) / n, e.converged);
    double s = 0;
    for (const double v : x) s += (v - e.mean) * (v - e.mean);
    r.naive.add(e.mean, std::sqrt(s / (n - 1) / n));
    if (bootstrap) {
      const BootstrapResult b = block_bootstrap_mean(x);
      r.boot.add(b.mean, b.error, (2.0 * double(b.tau.window) + 1.0) / n);  // its tau_int has Wolff's margin
    }
  }
  return r;
}

// (a): not low by more than 4 standard errors of the replica average; not high by more than Wolff's
// correction (its own average size <(2W+1)/n>: the correction is what makes the estimate
// conservative) plus 4 standard errors.
void expect_variance_right(const Coverage& c, const std::string& what) {
  std::printf("%s: %s\n", what.c_str(), describe(c).c_str());
  EXPECT_GT(c.ratio(), 1 - 4 * c.ratio_error()) << what << ": " << describe(c);
  EXPECT_LT(c.ratio(), 1 + c.wolff() + 4 * c.ratio_error()) << what << ": " << describe(c);
}
// (b)
void expect_chi2_in_range(const Coverage& c, const std::string& what) {
  EXPECT_GT(c.chi2_per_dof(), c.chi2_low()) << what << ": " << describe(c);
  EXPECT_LT(c.chi2_per_dof(), c.chi2_high()) << what << ": " << describe(c);
}
// (c): the naive error is rejected by both checks
void expect_rejected(const Coverage& c, const std::string& what) {
  std::printf("%s: %s\n", what.c_str(), describe(c).c_str());
  EXPECT_LT(c.ratio(), 1 - 4 * c.ratio_error()) << what << ": " << describe(c);
  EXPECT_GT(c.chi2_per_dof(), c.chi2_high()) << what << ": " << describe(c);
}

// Long series (n_eff ~ 250): checks (a), (b), (c), for the estimate and for the bootstrap. At this
// length the errors themselves scatter by about sqrt(5 / n_eff) = 14 %, which raises chi^2/R by about
// 1 + 2 (2W + 1)/n = 1.08 (Student's t); Wolff's correction, +4 % in variance, offsets half of it.
TEST(ErrorCoverage, Ar1LongSeriesMeanAndBootstrap) {
  const double rho = 0.9;  // tau_int = 9.5 samples
  const std::size_t n = 5000;
  const Runs r = cover(
      1000, variance_of_mean(n, rho, 1 / (1 - rho * rho)), [&](std::mt19937_64& g) { return ar1(n, rho, g); }, true,
      21);
  expect_variance_right(r.est, "AR(1) 0.9, estimate_mean");
  expect_chi2_in_range(r.est, "AR(1) 0.9, estimate_mean");
  EXPECT_LE(r.est.not_converged, 0.03 * 1000);  // the split-half check's 1 % false alarms (drift.hpp)
  expect_variance_right(r.boot, "AR(1) 0.9, bootstrap");
  expect_chi2_in_range(r.boot, "AR(1) 0.9, bootstrap");
  expect_rejected(r.naive, "AR(1) 0.9, sd/sqrt(n)");
}

TEST(ErrorCoverage, Ar1SlowLongSeries) {
  const double rho = 0.98;  // tau_int = 49.5 samples, n_eff 200
  const std::size_t n = 20000;
  const Runs r = cover(
      400, variance_of_mean(n, rho, 1 / (1 - rho * rho)), [&](std::mt19937_64& g) { return ar1(n, rho, g); }, false,
      22);
  expect_variance_right(r.est, "AR(1) 0.98, estimate_mean");
  expect_chi2_in_range(r.est, "AR(1) 0.98, estimate_mean");
  EXPECT_LE(r.est.not_converged, 0.03 * 400);  // the split-half check's 1 % false alarms (drift.hpp)
  expect_rejected(r.naive, "AR(1) 0.98, sd/sqrt(n)");
}

// A two-state signal, as R_k or the stress switching between flowing and thickened states.
TEST(ErrorCoverage, TelegraphMeanAndBootstrap) {
  const double flip = 0.025;    // mean dwell 40 samples, tau_int = 19.5
  const std::size_t n = 10000;  // n_eff 256
  const double r1 = 1 - 2 * flip;
  const Runs r = cover(
      1000, variance_of_mean(n, r1, 1.0), [&](std::mt19937_64& g) { return telegraph(n, flip, g); }, true, 23);
  expect_variance_right(r.est, "telegraph, estimate_mean");
  expect_chi2_in_range(r.est, "telegraph, estimate_mean");
  expect_variance_right(r.boot, "telegraph, bootstrap");
  expect_chi2_in_range(r.boot, "telegraph, bootstrap");
  expect_rejected(r.naive, "telegraph, sd/sqrt(n)");
}

// Shorter series (n_eff ~ 50): the variance is still right on average (a) and the naive error is
// rejected, but the errors scatter by ~30 %, so chi^2/R sits above 1 (Student's t with about
// n / (2W + 1) = 5 degrees of freedom): not tested here.
TEST(ErrorCoverage, ShortSeriesVarianceRightOnAverage) {
  for (const auto& [rho, n] : {std::pair{0.9, std::size_t{1000}}, std::pair{0.98, std::size_t{5000}}}) {
    const Runs r = cover(
        1000, variance_of_mean(n, rho, 1 / (1 - rho * rho)),
        [&, n = n, rho = rho](std::mt19937_64& g) { return ar1(n, rho, g); }, true, 24);
    const std::string what = "AR(1) " + std::to_string(rho) + ", n " + std::to_string(n);
    expect_variance_right(r.est, what + ", estimate_mean");
    expect_variance_right(r.boot, what + ", bootstrap");
    EXPECT_LT(r.naive.ratio(), 1 - 4 * r.naive.ratio_error()) << what << ": " << describe(r.naive);
  }
}

// Series shorter than a few correlation times: the estimate says "not converged" for most of them.
// True n_eff 2.5 and 5; flagged in about 90 % and 85 % of the replicas (measured); the test asks for
// 75 %, 4 binomial standard errors (0.018 at R = 400) below the lower.
TEST(ErrorCoverage, TooShortSeriesSayNotConverged) {
  for (const std::size_t n : {std::size_t{250}, std::size_t{500}}) {
    const double rho = 0.98;
    const Runs r = cover(
        400, variance_of_mean(n, rho, 1 / (1 - rho * rho)), [&](std::mt19937_64& g) { return ar1(n, rho, g); }, false,
        25);
    std::printf("AR(1) 0.98, n %zu: %d of 400 not converged\n", n, r.est.not_converged);
    EXPECT_GT(r.est.not_converged, 0.75 * 400) << "n " << n;
  }
  std::mt19937_64 rng(26);
  const MeanEstimate e = estimate_mean(ar1(300, 0.99, rng));
  EXPECT_FALSE(e.converged);
  EXPECT_NE(e.method.find("not converged: run longer"), std::string::npos) << e.method;
  EXPECT_EQ(estimate_mean(std::vector<double>{}).n, 0);
  EXPECT_EQ(estimate_mean(std::vector<double>{}).method, "no samples");
  const MeanEstimate one = estimate_mean(std::vector<double>{3.0});
  EXPECT_EQ(one.mean, 3.0);
  EXPECT_FALSE(one.converged);
  const MeanEstimate flat = estimate_mean(std::vector<double>(100, 2.0));
  EXPECT_EQ(flat.mean, 2.0);
  EXPECT_EQ(flat.error, 0.0);
  EXPECT_TRUE(flat.converged);
}

// A spiky functional of a slow network, as S_4 below the DST jump: rare small clusters (a spike
// of Exp(1) size with probability q = 0.04 + 0.06 z) whose rate follows a slow two-state network
// z in {0, 1} (flip 0.01 per sample, tau_int ~ 50); the network is observed as the mean degree
// d = z + noise. The spikes hide the slow part from the series' own Sokal window (rho(1) ~ 0.007),
// which closes after a few samples and misses 40 % of the variance of the mean; summed over the
// network's window (BootstrapOptions::reference) the error covers. Exact variance of the mean:
// Cov(S_t, S_t+u) = 0.06^2 var(z) r^u for u > 0 (r = 1 - 2 flip, var(z) = 1/4), Var S = E q E X^2 - (E q)^2.
TEST(ErrorCoverage, SpikySeriesOfASlowNetworkNeedsTheNetworksWindow) {
  const double flip = 0.01, r1 = 1 - 2 * flip, a = 0.04, b = 0.06;
  const std::size_t n = 50000;
  const double mean_q = a + b / 2, c = b * b / 4, var_s = mean_q * 2.0 - mean_q * mean_q;
  const double V = (var_s - c) / double(n) + variance_of_mean(n, r1, c);
  Coverage own, with_ref;
  own.V = with_ref.V = V;
  std::mt19937_64 rng(27);
  std::uniform_real_distribution<double> u;
  std::exponential_distribution<double> size(1.0);
  std::normal_distribution<double> g;
  for (int rep = 0; rep < 400; ++rep) {
    std::vector<double> s(n), degree(n);
    double z = u(rng) < 0.5 ? 0.0 : 1.0;
    for (std::size_t t = 0; t < n; ++t) {
      s[t] = u(rng) < a + b * z ? size(rng) : 0.0;
      degree[t] = z + 0.3 * g(rng);
      if (u(rng) < flip) z = 1 - z;
    }
    const BootstrapResult alone = block_bootstrap_mean(s);
    BootstrapOptions o;
    o.reference = autocorrelation_time(degree);
    const BootstrapResult shared = block_bootstrap_mean(s, o);
    // The own window's error before the drift check, which catches some of these replicas (their
    // halves' errors miss the slow part too).
    own.add(alone.mean - mean_q, alone.stationary_error, (2.0 * double(alone.tau.window) + 1.0) / double(n));
    with_ref.add(shared.mean - mean_q, shared.error, (2.0 * double(shared.tau.window) + 1.0) / double(n));
  }
  expect_rejected(own, "spiky series, its own window");
  expect_variance_right(with_ref, "spiky series, the network's window");
  expect_chi2_in_range(with_ref, "spiky series, the network's window");
}

// A run that still relaxes inside its averaging window (drift.hpp): AR(1) rho 0.9 (V = 19/n) plus
// a linear drift of total size D. (a) Without drift the split-half check fires in about 1 % of the
// replicas (its 99 % level; measured 5 of 400); (b) a drift of D = 60 sqrt(V), whose halves differ
// by 30 sqrt(V), is flagged by both estimators in most replicas (measured 91 of 100: the drift also
// lengthens each half's tau_int, which lowers z), and a flagged estimate's error is then at least
// the halves' difference: for a linear drift, the distance from the window's mean to the run's
// latest state.
TEST(ErrorCoverage, DriftingSeriesIsFlaggedAndItsErrorHoldsTheDrift) {
  const std::size_t n = 4000;
  const double rho = 0.9, V = variance_of_mean(n, rho, 1 / (1 - rho * rho)), sd = std::sqrt(V);
  std::mt19937_64 rng(29);
  const auto drifting = [&](double D) {
    std::vector<double> x = ar1(n, rho, rng);
    for (std::size_t t = 0; t < n; ++t) x[t] -= D * double(t) / double(n);
    return x;
  };
  const int R = 400;
  int flagged = 0;
  for (int rep = 0; rep < R; ++rep) flagged += estimate_mean(drifting(0.0)).method.find("drifts") != std::string::npos;
  int found = 0;
  for (int rep = 0; rep < 100; ++rep) {
    const std::vector<double> x = drifting(60 * sd);
    const MeanEstimate e = estimate_mean(x);
    const BootstrapResult b = block_bootstrap_mean(x);
    const DriftCheck d = split_half_drift(x);
    if (!d.drifting) continue;
    ++found;
    EXPECT_NE(e.method.find("drifts"), std::string::npos) << e.method;
    EXPECT_FALSE(e.converged);
    EXPECT_TRUE(b.drift.drifting);
    EXPECT_FALSE(b.converged()) << b.method();
    EXPECT_GE(e.error, d.systematic());
    EXPECT_GE(b.error, b.drift.systematic());
    EXPECT_GT(d.systematic(), 0.6 * 30 * sd);
  }
  std::printf("stationary: %d of %d flagged; D = 60 sqrt(V): %d of 100 flagged\n", flagged, R, found);
  EXPECT_LE(flagged, 0.03 * R);  // 1 % expected; 3 % is 4 binomial standard errors above
  EXPECT_GE(found, 80);
}

// A reference that has not converged makes the derived series say so.
TEST(ErrorCoverage, DerivedSeriesInheritsTheReferencesConvergence) {
  std::mt19937_64 rng(28);
  const std::vector<double> fast = ar1(2000, 0.0, rng);
  EXPECT_TRUE(block_bootstrap_mean(fast).converged());
  BootstrapOptions o;
  o.reference = autocorrelation_time(ar1(2000, 0.999, rng));
  const BootstrapResult b = block_bootstrap_mean(fast, o);
  EXPECT_FALSE(b.converged());
  EXPECT_NE(b.method().find("contact network"), std::string::npos) << b.method();
}

}  // namespace
}  // namespace thicken::analysis
