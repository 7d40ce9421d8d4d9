#pragma once
// Integrated autocorrelation time of a time series: the error of its mean (mean_error.hpp) and the
// block length of the bootstrap (bootstrap.hpp) both come from it.
//
// tau_int = 1/2 + sum_{t=1}^{W} rho(t), in samples, with Sokal's automatic window: the smallest W
// with W >= c tau_int(W) (A. Sokal, "Monte Carlo methods in statistical mechanics", 1996). The
// autocovariances are the unbiased ones (divided by n - t) about the sample mean, whose bias (every
// Gamma(t) is low by about the variance of the mean) is corrected as in U. Wolff, Comput. Phys.
// Commun. 156, 143 (2004): C_F = sum_{|t|<=W} Gamma(t) is multiplied by 1 + (2W + 1)/n and
// Gamma(0) raised by C_F / n. The lag products come from one FFT pair: O(n log n).
#include <cstdint>
#include <span>

namespace thicken::analysis {

// c = 10, above the usual 4..8: stress series of a thickening suspension decay fast (tau ~ 10
// samples) and then keep a weak slow tail (rho ~ 0.1 over ~100 samples, the switching between
// flowing and thickened states) that a window of 5-8 tau_int stops before (docs/numerics.md).
inline constexpr double kSokalWindow = 10.0;

struct AutocorrelationTime {
  std::int64_t n = 0;
  double tau_int = 0.5;           // samples, bias-corrected, at least 1/2 (uncorrelated)
  double variance = 0.0;          // Gamma(0), bias-corrected
  double variance_of_mean = 0.0;  // 2 tau_int variance / n
  std::int64_t window = 0;        // W, samples
  bool window_closed = false;     // W >= c tau_int(W) happened before lag n/2
  double n_eff() const { return n > 0 ? double(n) / (2.0 * tau_int) : 0.0; }
  // Relative standard deviation of sqrt(variance_of_mean) from var(tau)/tau^2 = 2 (2W + 1)/n
  // (Madras & Sokal, J. Stat. Phys. 50, 109 (1988)).
  double relative_error() const;
};

// min_window: the window does not close before this lag. The cluster figures are functionals of the
// contact network, so their autocorrelation is summed at least over the network's own window (the
// Sokal window of the mean degree, run_summary.cpp): a spiky series such as S_4 below the DST jump
// (rare small clusters) otherwise closes its window on its fast noise and misses the slow switching
// of the network it derives from (docs/numerics.md, validation/RESULTS.md "seed coverage").
AutocorrelationTime autocorrelation_time(std::span<const double> x, double c = kSokalWindow,
                                         std::int64_t min_window = 0);

// autocorrelation_time(x, c).tau_int. A series without variance returns 0.5.
double integrated_autocorrelation_time(std::span<const double> x, double c = kSokalWindow);

}  // namespace thicken::analysis
