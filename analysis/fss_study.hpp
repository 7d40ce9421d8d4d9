#pragma once
// The finite-size-scaling study of a sweep (`thicken fss`, model.md §8) on the collapse of fss.hpp:
// rate_c and nu from the collapse of R, the exponent ratios of P, S and S_max at them, the
// exponents and the hyperscaling sum 2 beta/nu + gamma/nu (= d = 3).
//
// The collapse of R is fitted to logit R (fss_points.hpp, logit_curves), from the best point of a
// scan of Q over rate_c and nu, refined by Nelder-Mead.
//
// Statistical errors: replicas of the measurements (fss_points.hpp: blocks of the snapshot series
// and seeds, or the binomial of R's independent snapshots), each fitted exactly as the measurements
// are, from its own scan, never from the measurements' optimum. A value's 68 % interval is Efron's
// bias-corrected percentile interval of the replicas; its error is half its width. Systematic
// spread, beside it: the largest change of each value over fitting windows (the one or two outermost
// rates dropped on either side) and its change without the smallest size.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "analysis/fss.hpp"
#include "analysis/fss_points.hpp"

namespace thicken::analysis {

// "" when at least two sizes' R takes values on both sides of 1/2; else why there is no rate_c.
std::string crossing_refusal(const std::vector<FssCurve>& R);

// A value with its statistical interval and its systematic spreads.
struct FssValue {
  double value = NAN;             // fitted to the measurements
  double lo = NAN, hi = NAN;      // 68 % interval (bias-corrected percentiles of the replicas)
  double median = NAN;            // the replicas' median
  double windows = NAN;           // largest |change| over the fitting windows (NaN: no window)
  double without_smallest = NAN;  // change without the smallest size (NaN: fewer than 3 sizes)
  double error() const { return 0.5 * (hi - lo); }
};

// An exponent ratio: y = L^(-a) A collapses at R's rate_c and nu.
struct FssRatio {
  std::string column;  // its column of the sweep table without k: "P_", "S_", "S_max_"
  std::string name;    // "beta/nu", "gamma/nu", "1/(sigma nu)"
  double sign = 1;     // the ratio is sign * a
  FssResult fit;       // a at the measurements' rate_c and nu, and its quality
  FssValue a;
};

// P, S and S_max in that order (columns 1, 2, 3 of fss_points.hpp), without fits.
std::vector<FssRatio> fss_ratios();

// A refit of the measurements in a window of rates or without the smallest size.
struct FssVariant {
  std::string what;  // "rates 3..12", "without L = 11.64"
  double rate_c = NAN, nu = NAN;
  bool used = false;  // false: too few rates or sizes, no crossing, or a refused collapse
};

struct FssStudyOptions {
  int replicas = 200;  // resamples of the measurements (0: no statistical errors)
  std::uint64_t seed = 1;
  bool ratios = true;   // false: R alone (rate_c, nu)
  bool spreads = true;  // false: no windows and no refit without the smallest size
};

struct FssStudy {
  FssResult R;  // the collapse of R: rate_c, nu, quality
  std::vector<FssRatio> ratios;
  FssValue rate_c, nu, beta, gamma, sigma;
  FssValue hyperscaling;         // 2 beta/nu + gamma/nu, each replica's own sum
  int replicas = 0, failed = 0;  // replicas fitted, and those whose R collapse failed (left out)
  std::vector<FssVariant> variants;
  // Not empty: no result. The column (without k) and why.
  std::string refused_column, refusal;
};

// points: the measurements (group_points); their R must cross 1/2 (crossing_refusal "").
FssStudy study_fss(const std::vector<FssPoint>& points, const FssStudyOptions& o = {});

}  // namespace thicken::analysis
