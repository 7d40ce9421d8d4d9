#pragma once
// The standard error of the mean of a correlated time series, for every time-series average of a
// run (eta_r, sigma_xz, N1, N2, contacts per particle): error = sqrt(2 tau_int var / n) with tau_int
// from Sokal's window and Wolff's bias correction (autocorrelation.hpp). The bootstrap of the cluster
// figures takes its block length from the same tau_int (bootstrap.hpp), so both report the same
// error of a mean on average (tests/analysis/test_error_coverage.cpp).
//
// The estimate is "not converged" when the window did not close before lag n/2 or the estimated
// n_eff = n / (2 tau_int) is below kMinEffectiveSamples: the method string then says "not converged:
// run longer". Why 20 and not 10: a series shorter than its correlation time looks less correlated
// than it is (its autocovariances about its own mean must sum to zero), so n_eff is overestimated:
// AR(1) series with a true n_eff of 2.5 and 5 give an estimate of 10 or more in about half the
// cases, of 20 or more in 10-15 % (tests/analysis/test_error_coverage.cpp). The error of the error
// is about sqrt(5 / n_eff) (50 % at n_eff 20); the method string gives it.
//
// A series whose halves differ beyond their errors (drift.hpp) is not converged either, and its
// error is at least that difference.
#include <span>
#include <string>

#include "analysis/autocorrelation.hpp"
#include "analysis/results.hpp"

namespace thicken::analysis {

inline constexpr double kMinEffectiveSamples = 20.0;

struct MeanEstimate : Estimate {
  double tau_int = 0.5;  // samples; n_eff = n / (2 tau_int)
  bool converged = false;
};

// mean, error, n, block (= the window W, samples), method, tau_int, n_eff, converged. An empty
// series gives n = 0, mean = error = 0 and method "no samples"; a single sample gives its value,
// error 0, not converged.
MeanEstimate estimate_mean(std::span<const double> x);

// "" when a has enough effective samples, else "not converged: run longer (...why...)".
std::string convergence_note(const AutocorrelationTime& a);

}  // namespace thicken::analysis
