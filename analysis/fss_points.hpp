#pragma once
// The measurements a finite-size-scaling study (fss_study.hpp) is fitted to, and how they are
// resampled for its errors: a point per system size and rate, made of the runs (seeds) that
// measured it.
//
// R's error is binomial. A run's R is the fraction of its snapshots that percolate, and its n_eff
// snapshots are independent (n / (2 tau_int), the run summary's; the contact network's for a run
// with R = 0 or 1 throughout). A point's R counts the percolating snapshots of its runs over all
// their independent ones (at least the runs' spread as an error, as analysis/repeats.hpp does), and
// its error is the binomial sd sqrt(p (1 - p) / n) at Jeffreys' p = (R n + 1/2) / (n + 1): about
// sqrt(R (1 - R) / n) in between, and 0.7 / n rather than 0 at a saturated point, whose n
// snapshots bound how far from 0 or 1 it may be.
//
// Resampling (one replica of the study's data): the runs of a point drawn with replacement (seeds),
// then each run resampled from what is known of it:
// - its per-snapshot series, when at hand: circular blocks of its bootstrap's block length, the
//   same blocks for R, P, S and S_max (so that a replica keeps their correlation);
// - else the table's means: R as Binomial(n, R) / n with n = n_eff, P, S and S_max as Gaussians of
//   their standard errors (all the table keeps).
// A run with R = 0 or 1 at every snapshot cannot vary either way. At the edge of its plateau (next
// in rate to a point of its size that is not saturated the same way) its p is drawn from Jeffreys'
// posterior Beta(1/2, n + 1/2) first (its snapshots allow p up to a few / n); deeper in the plateau
// it stays, bounded by the edge since R only grows with the rate (docs/science.md compares drawing
// every saturated point, or none).
// Never the values fitted: a replica is new measurements, fitted afresh.
#include <array>
#include <cstdint>
#include <random>
#include <vector>

#include "analysis/fss.hpp"

namespace thicken::analysis {

// The columns of a point: 0 R, 1 P, 2 S, 3 S_max.
inline constexpr int kFssColumns = 4;

struct FssRun {
  std::array<double, kFssColumns> mean{}, error{};  // R's error unused: it is binomial
  double n_eff = 0;                                 // R's independent snapshots
  // Per-snapshot values past strain_min (R as 0 or 1), all of one length, or all empty: only the
  // means are known. block: the run's bootstrap block length, in snapshots.
  std::array<std::vector<double>, kFssColumns> series;
  std::int64_t block = 1;
  bool has_series() const { return !series[0].empty(); }
};

struct FssPoint {
  double L = 0, rate = 0;
  std::vector<FssRun> runs;
};

// Jeffreys-smoothed binomial sd of a fraction R of n independent snapshots (above).
double binomial_error(double R, double n);

// R and n over a point's runs (above). n = 0 without runs.
struct FssCount {
  double R = 0, n = 0;
};
FssCount combine_counts(const std::vector<FssRun>& runs);

// Runs with their L and rate grouped into points, sorted by L, then rate.
struct FssRunAt {
  double L = 0, rate = 0;
  FssRun run;
};
std::vector<FssPoint> group_points(const std::vector<FssRunAt>& runs);

// One curve per size of column q (in order of L, rates ascending): R with its binomial error, or
// P, S, S_max combined over runs by analysis/repeats.hpp (an error of 0 raised to 1e-3 |A|, so that
// the collapse's weights stay finite). Sizes with fewer than 3 rates are left out.
std::vector<FssCurve> fss_curves(const std::vector<FssPoint>& points, int q);

// R's curves as the collapse of R fits them: the mean and sd of logit(p) over Jeffreys' posterior
// Beta(k + 1/2, n - k + 1/2) of k = R n percolating snapshots in n (digamma(k + 1/2) -
// digamma(n - k + 1/2) and the root of the trigammas' sum), sizes with fewer than 3 rates left out.
// R = f(x) collapses exactly when logit R does; but f rises within a grid step at the largest sizes,
// and the straight lines of the collapse quality between bracketing points are far from f there,
// not from logit f (straight for a logistic f, nearly so for others): on the paper's grid the
// collapse of R itself puts nu near 1 whatever the true nu. A saturated point is about
// -+(log n + 2) +- 2.2: below the unsaturated, and loosely (test_fss_coverage.cpp, docs/science.md).
std::vector<FssCurve> logit_curves(const std::vector<FssPoint>& points);

// One replica of the measurements (above).
std::vector<FssPoint> resample_points(const std::vector<FssPoint>& points, std::mt19937_64& rng);

}  // namespace thicken::analysis
