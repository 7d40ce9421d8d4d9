// Finite-size-scaling collapses with known answers (analysis/fss.hpp, fss_study.hpp): synthetic
// curves drawn from a chosen scaling function give back their exponents (a binomial study within 3 of
// its errors), and 3D site percolation (p_c = 0.3116, nu = 0.876) is recovered within 0.05 from
// L = 16, 24, 32. The errors' coverage: tests/apps/test_fss_coverage.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "analysis/fss.hpp"
#include "analysis/fss_study.hpp"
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

// R = k / n of n = 400 independent snapshots at p = f((rho - 2) L^(1/0.8)), 25 rates per size.
TEST(Fss, BinomialSpanningProbabilityGivesItsCriticalPointAndNuWithinItsErrors) {
  std::mt19937_64 rng(31);
  std::vector<FssRunAt> runs;
  for (const double L : {8.0, 16.0, 32.0})
    for (int i = 0; i <= 24; ++i) {
      const double rho = 1.9 + 0.2 * i / 24.0;
      std::binomial_distribution<int> b(400, step_function((rho - 2.0) * std::pow(L, 1 / 0.8)));
      FssRunAt r{L, rho, {}};
      r.run.mean = {b(rng) / 400.0, NAN, NAN, NAN};
      r.run.n_eff = 400;
      runs.push_back(r);
    }
  FssStudyOptions o;
  o.replicas = 40, o.ratios = false, o.spreads = false;
  const FssStudy st = study_fss(group_points(runs), o);
  std::printf("rho_c %.4f +- %.4f, nu %.4f +- %.4f, Q %.3f over %lld points\n", st.rate_c.value, st.rate_c.error(),
              st.nu.value, st.nu.error(), st.R.quality, static_cast<long long>(st.R.points));
  EXPECT_TRUE(st.R.converged);
  EXPECT_EQ(st.failed, 0);
  EXPECT_GT(st.rate_c.error(), 0);
  EXPECT_LT(st.rate_c.lo, st.rate_c.hi);
  EXPECT_NEAR(st.rate_c.value, 2.0, 3 * st.rate_c.error());
  EXPECT_NEAR(st.nu.value, 0.8, 3 * st.nu.error());
  EXPECT_LT(st.nu.error(), 0.1);  // 75 points of 400 snapshots pin nu
}

TEST(Fss, SyntheticAmplitudeExponentWithTheCriticalPointHeld) {
  // S-like: a peak growing as L^1.7, 2 % noise; rho_c and nu fixed as the R fit would give them
  // (the 2 % noise on 25 rates of 3 sizes moves a by about 0.01)
  const auto d = synthetic(2.0, 0.8, 1.7, bump, 0.02, 0.0, 32);
  FssOptions o;
  o.fit = {false, false, true};
  const FssResult r = fit_collapse(d, {2.0, 0.8, -1.0}, {0.0, 0.0, 0.3}, o);
  std::printf("a %.4f, Q %.3f\n", r.p.a, r.quality);
  EXPECT_NEAR(r.p.a, 1.7, 0.05);
  EXPECT_GT(r.quality, 0.5);
  EXPECT_LT(r.quality, 2.0);
}

// Wrapping (winding) spanning probability, L = 16, 24, 32, p from 0.300 to 0.324. Two stages, as
// with real data: the whole range, then the window p_c +- 0.01 around its p_c. Measured: whole range
// p_c 0.3118, nu 0.866; window p_c 0.3116, nu 0.919. Corrections to scaling pull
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
  const FssOptions whole;
  const FssResult first = fit_collapse(d, {0.30, 1.0, 0.0}, {0.01, 0.2, 0.0}, whole);
  FssOptions near = whole;
  near.rho_min = first.p.rho_c - 0.01, near.rho_max = first.p.rho_c + 0.01;
  const FssResult r = fit_collapse(d, first.p, {0.003, 0.2, 0.0}, near);
  std::printf("site percolation: whole range p_c %.4f nu %.3f Q %.3f; window p_c %.4f, nu %.3f, Q %.3f (%lld points)\n",
              first.p.rho_c, first.p.nu, first.quality, r.p.rho_c, r.p.nu, r.quality, static_cast<long long>(r.points));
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
