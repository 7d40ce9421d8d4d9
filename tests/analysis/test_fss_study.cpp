// The measurements of a finite-size-scaling study (analysis/fss_points.hpp): runs become one point per
// size and rate (seeds counted together, at least their spread), R's binomial error is finite at 0
// and 1, a replica resamples blocks of a run's series and draws a saturated R only at the edge of its
// plateau; R without a crossing of 1/2 is refused with the reason (fss_study.hpp). The whole study on
// a synthetic sweep: tests/apps/test_fss_command.cpp; its coverage: tests/apps/test_fss_coverage.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "analysis/fss_study.hpp"
#include "analysis/run_summary.hpp"

namespace thicken::analysis {
namespace {

FssRunAt run_at(double L, double rate, double R, double n_eff) {
  FssRunAt r{L, rate, {}};
  r.run.mean = {R, 0.1 * R, 2.0, 3.0};
  r.run.error = {0, 0.01, 0.1, 0.1};
  r.run.n_eff = n_eff;
  return r;
}

TEST(FssPoints, RunsBecomeOnePointPerSizeAndRateWithSeedsCounted) {
  // L = 8: rates 1, 2, 3 (rate 2 twice: two seeds); L = 16: two rates only (left out of the curves).
  const auto points = group_points({run_at(8, 2, 0.4, 50), run_at(16, 1, 0.2, 50), run_at(8, 1, 0.1, 50),
                                    run_at(8, 2, 0.6, 150), run_at(8, 3, 0.9, 50), run_at(16, 2, 0.5, 50)});
  ASSERT_EQ(points.size(), 5u);
  EXPECT_EQ(points[1].L, 8);
  EXPECT_EQ(points[1].rate, 2);
  EXPECT_EQ(points[1].runs.size(), 2u);
  // the two seeds' snapshots counted together: (0.4 50 + 0.6 150) / 200; their spread (0.2 / sqrt(2)
  // for 2 seeds) is larger than the binomial error of 200 snapshots, so n comes from it
  const FssCount c = combine_counts(points[1].runs);
  EXPECT_DOUBLE_EQ(c.R, 0.55);
  EXPECT_NEAR(c.n, 0.55 * 0.45 * 2 / 0.02, 1e-9);
  const auto R = fss_curves(points, 0);
  ASSERT_EQ(R.size(), 1u);
  EXPECT_EQ(R[0].rho, (std::vector<double>{1, 2, 3}));
  EXPECT_DOUBLE_EQ(R[0].A[1], 0.55);
  EXPECT_NEAR(R[0].dA[1], binomial_error(0.55, c.n), 1e-12);
  const auto S = fss_curves(points, 2);  // S by analysis/repeats.hpp: equal values, no spread
  EXPECT_DOUBLE_EQ(S[0].A[1], 2.0);
}

TEST(FssPoints, BinomialErrorIsFiniteAtZeroAndOneAndBinomialBetween) {
  EXPECT_NEAR(binomial_error(0.0, 100), std::sqrt(0.5 / 101 * (1 - 0.5 / 101) / 100), 1e-12);
  EXPECT_GT(binomial_error(0.0, 100), 0.0);
  EXPECT_DOUBLE_EQ(binomial_error(1.0, 100), binomial_error(0.0, 100));
  EXPECT_NEAR(binomial_error(0.3, 1e4), std::sqrt(0.3 * 0.7 / 1e4), 1e-6);
  // the logit curves: a saturated point below the unsaturated ones, with a larger error
  const auto points = group_points({run_at(8, 1, 0.0, 100), run_at(8, 2, 0.5, 100), run_at(8, 3, 0.9, 100)});
  const auto c = logit_curves(points);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_NEAR(c[0].A[1], 0.0, 1e-12);
  EXPECT_NEAR(c[0].A[2], std::log(0.9 / 0.1), 0.05);
  EXPECT_LT(c[0].A[0], -std::log(201.0));  // the posterior mean of logit p lies below Haldane's value
  EXPECT_GT(c[0].dA[0], 3 * c[0].dA[1]);
}

TEST(FssPoints, ReplicasResampleBlocksAndVaryASaturatedRunOnlyAtTheEdgeOfItsPlateau) {
  // one size, rates 1..4: R 0, 0, 0.5 (a series of blocks of 10), 1
  std::vector<FssRunAt> runs = {run_at(8, 1, 0, 60), run_at(8, 2, 0, 60), run_at(8, 3, 0.5, 60), run_at(8, 4, 1, 60)};
  FssRun& mid = runs[2].run;
  for (int i = 0; i < 200; ++i) {
    const double v = (i / 10) % 2;
    mid.series[0].push_back(v), mid.series[1].push_back(0.1 * v), mid.series[2].push_back(2),
        mid.series[3].push_back(3);
  }
  mid.block = 10;
  const auto points = group_points(runs);
  std::mt19937_64 rng(7);
  double s1 = 0, s2 = 0, varied[4] = {0, 0, 0, 0};
  const int B = 400;
  for (int b = 0; b < B; ++b) {
    const auto r = resample_points(points, rng);
    for (int q = 0; q < 4; ++q) varied[q] += r[q].runs[0].mean[0] != points[q].runs[0].mean[0];
    const double R = r[2].runs[0].mean[0];
    s1 += R, s2 += R * R;
    EXPECT_NEAR(r[2].runs[0].mean[1], 0.1 * R, 1e-12);  // the same blocks for P
  }
  EXPECT_EQ(varied[0], 0);        // deep in the plateau: stays 0
  EXPECT_GT(varied[1], 0.2 * B);  // its edge: Jeffreys' p = 0.5 / 61 gives 1 - e^-0.5 = 39 % nonzero
  EXPECT_LT(varied[1], 0.6 * B);
  EXPECT_GT(varied[3], 0.2 * B);  // the other edge
  // blocks of 10 at a uniform phase of a square wave of period 20 have means uniform on [0, 1]:
  // 20 of them, sd sqrt(1 / 12 / 20) = 0.065 (single snapshots resampled would give 0.035)
  const double sd = std::sqrt(s2 / B - (s1 / B) * (s1 / B));
  EXPECT_NEAR(s1 / B, 0.5, 0.02);
  EXPECT_NEAR(sd, std::sqrt(1.0 / 12 / 20), 0.012);
}

// R's n_eff from the run summary: n / (2 tau_int) of its own series, and, where R is 0 at every
// snapshot, the contact network's (its mean degree an AR(1) series with tau_int 5.5).
TEST(FssPoints, RunSummaryCountsRsIndependentSnapshotsAndTheNetworksWhereRIsSaturated) {
  constexpr int n = 20000;
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g;
  std::vector<SampleResult> flat(n), iid(n);
  std::vector<double> degree(n);
  double z = 0;
  for (int i = 0; i < n; ++i) {
    z = 0.833 * z + std::sqrt(1 - 0.833 * 0.833) * g(rng);  // tau_int (1 + a) / (2 (1 - a)) = 5.5
    degree[i] = z;
    for (auto* s : {&flat[i], &iid[i]}) s->strain = i, s->mean_degree = z, s->kneighbour.resize(1);
    iid[i].kneighbour[0].percolating = g(rng) > 0;  // independent of the network: n_eff about n
  }
  SummaryOptions o;
  o.strain_min = -1, o.resamples = 20;
  const double saturated = summarize(flat, o).kneighbour[0].R.n_eff;
  const double independent = summarize(iid, o).kneighbour[0].R.n_eff;
  EXPECT_DOUBLE_EQ(saturated, n / (2 * autocorrelation_time(degree).tau_int));
  EXPECT_NEAR(saturated, n / 11.0, 0.15 * n / 11.0);  // tau_int of 20000 samples: about 7 % uncertain
  EXPECT_NEAR(independent, n, 0.3 * n);               // summed over the network's window of some 55 lags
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
