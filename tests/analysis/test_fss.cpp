// Finite-size-scaling collapses with known answers (analysis/fss.hpp): synthetic curves drawn from
// a chosen scaling function, exponents and noise are recovered within their bootstrap errors, and
// 3D site percolation (p_c = 0.3116, nu = 0.876) is recovered within 0.05 from L = 16, 24, 32.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "analysis/fss.hpp"
#include "fixtures.hpp"

namespace thicken::analysis {
namespace {

// A(rho; L) = L^a f((rho - rho_c) L^(1/nu)) with Gaussian noise of standard deviation rel*|A| + abs.
std::vector<FssCurve> synthetic(double rho_c, double nu, double a, double (*f)(double), double rel, double abs,
                                std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g;
  std::vector<FssCurve> out;
  for (const double L : {8.0, 16.0, 32.0}) {
    FssCurve c;
    c.L = L;
    for (int i = 0; i <= 24; ++i) {
      const double rho = rho_c - 0.1 + 0.2 * i / 24.0;
      const double A = std::pow(L, a) * f((rho - rho_c) * std::pow(L, 1 / nu));
      const double e = rel * std::abs(A) + abs;
      c.rho.push_back(rho), c.A.push_back(A + e * g(rng)), c.dA.push_back(e);
    }
    out.push_back(c);
  }
  return out;
}

double step_function(double x) { return 0.5 * (1 + std::tanh(x)); }
double bump(double x) { return 1.0 / (1.0 + x * x); }

TEST(Fss, SyntheticSpanningProbabilityGivesItsCriticalPointAndNu) {
  const auto d = synthetic(2.0, 0.8, 0.0, step_function, 0.0, 0.01, 31);
  FssOptions o;
  o.bootstrap = 40;
  const FssResult r = fit_collapse(d, {1.9, 1.0, 0.0}, {0.05, 0.1, 0.0}, o);
  std::printf("rho_c %.4f +- %.4f, nu %.4f +- %.4f, Q %.3f over %lld points\n", r.p.rho_c, r.error.rho_c, r.p.nu,
              r.error.nu, r.quality, static_cast<long long>(r.points));
  EXPECT_TRUE(r.converged);
  EXPECT_GT(r.error.rho_c, 0);
  EXPECT_NEAR(r.p.rho_c, 2.0, 3 * r.error.rho_c);
  EXPECT_NEAR(r.p.nu, 0.8, 3 * r.error.nu);
  EXPECT_GT(r.quality, 0.5);  // noise of the stated size: Q about 1
  EXPECT_LT(r.quality, 2.0);
  // the collapse is much worse away from the answer
  EXPECT_GT(collapse_quality(d, {2.0, 1.2, 0.0}, -1e300, 1e300), 5 * r.quality);
}

TEST(Fss, SyntheticAmplitudeExponentWithTheCriticalPointHeld) {
  // S-like: a peak growing as L^1.7, 2 % noise; rho_c and nu fixed as the R fit would give them
  const auto d = synthetic(2.0, 0.8, 1.7, bump, 0.02, 0.0, 32);
  FssOptions o;
  o.fit = {false, false, true};
  o.bootstrap = 40;
  const FssResult r = fit_collapse(d, {2.0, 0.8, -1.0}, {0.0, 0.0, 0.3}, o);
  std::printf("a %.4f +- %.4f, Q %.3f\n", r.p.a, r.error.a, r.quality);
  EXPECT_NEAR(r.p.a, 1.7, 3 * r.error.a);
  EXPECT_LT(r.error.a, 0.05);
  EXPECT_GT(r.quality, 0.5);
  EXPECT_LT(r.quality, 2.0);
}

// Wrapping (winding) spanning probability, L = 16, 24, 32, p from 0.300 to 0.324. Two stages, as
// with real data: the whole range, then the window p_c +- 0.01 around its p_c. Measured: whole range
// p_c 0.3118, nu 0.866; window p_c 0.3116 +- 0.0005, nu 0.919 +- 0.082. Corrections to scaling pull
// nu low far from p_c (p from 0.29 to 0.335 gave 0.81); both stages must be within 0.05 of 0.876.
TEST(Fss, SitePercolationOnTheCubicLattice) {
  std::vector<double> ps;
  for (int i = 0; i <= 12; ++i) ps.push_back(0.300 + 0.024 * i / 12.0);
  std::vector<FssCurve> d;
  const int reps[] = {1200, 600, 300};
  int n = 0;
  for (const int L : {16, 24, 32}) {
    const testing::Curve c = testing::spanning_curve(L, reps[n], ps, 40 + L);
    FssCurve f;
    f.L = L;
    for (std::size_t q = 0; q < ps.size(); ++q) {
      const double R = c.wrap[q];
      f.rho.push_back(ps[q]), f.A.push_back(R);
      f.dA.push_back(std::sqrt(std::max(R * (1 - R), 1.0 / reps[n]) / reps[n]));  // binomial, never 0
    }
    d.push_back(f);
    ++n;
  }
  FssOptions whole;
  whole.bootstrap = 0;
  const FssResult first = fit_collapse(d, {0.30, 1.0, 0.0}, {0.01, 0.2, 0.0}, whole);
  FssOptions near = whole;
  near.bootstrap = 30;
  near.rho_min = first.p.rho_c - 0.01, near.rho_max = first.p.rho_c + 0.01;
  const FssResult r = fit_collapse(d, first.p, {0.003, 0.2, 0.0}, near);
  std::printf(
      "site percolation: whole range p_c %.4f nu %.3f Q %.3f; window p_c %.4f +- %.4f, nu %.3f +- %.3f, "
      "Q %.3f (%lld points)\n",
      first.p.rho_c, first.p.nu, first.quality, r.p.rho_c, r.error.rho_c, r.p.nu, r.error.nu, r.quality,
      static_cast<long long>(r.points));
  EXPECT_NEAR(first.p.rho_c, 0.3116, 0.003);
  EXPECT_NEAR(first.p.nu, 0.876, 0.05);
  EXPECT_NEAR(r.p.rho_c, 0.3116, 0.003);
  EXPECT_NEAR(r.p.nu, 0.876, 0.05);
}

TEST(Fss, NelderMeadFindsTheMinimumOfRosenbrock) {
  bool ok = false;
  const auto x = nelder_mead(
      [](const std::vector<double>& v) { return 100 * std::pow(v[1] - v[0] * v[0], 2) + std::pow(1 - v[0], 2); },
      {-1.2, 1.0}, {0.5, 0.5}, 1e-14, 10000, &ok);
  EXPECT_TRUE(ok);
  EXPECT_NEAR(x[0], 1.0, 1e-3);
  EXPECT_NEAR(x[1], 1.0, 2e-3);
}

}  // namespace
}  // namespace thicken::analysis
