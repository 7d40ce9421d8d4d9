#pragma once
// Split-half stationarity check of a run average (Geweke's diagnostic with two halves): the means of
// the first and the second half of the averaged samples and their difference over its standard
// error, each half's error from its own tau_int (autocorrelation.hpp). A stationary series exceeds
// |z| = 2.576 in 1 % of runs. A series that still relaxes inside the averaging window does so more
// often: below the DST jump eta_r, the contact network and the cluster figures drift down over 20
// strain units in several seeds (validation/RESULTS.md, "Seed coverage"), and no error of a stationary
// series covers the spread of such runs. Then the window's mean depends on where the window sits:
// the error is raised to at least the difference of the halves (for a linear drift, the distance
// from the window's mean to the run's latest state), and the estimate is not converged. On the 8
// seeds at rate 2 that puts chi^2/dof of eta_r, S_4, S_max_4 and the mean degree in their 95 %
// range and leaves rate 5 as it was; a drift too small to detect still widens the spread of runs
// beyond their errors (tests/analysis/test_error_coverage.cpp): only longer runs remove it.
#include <cstdint>
#include <span>
#include <string>

namespace thicken::analysis {

inline constexpr double kDriftZ = 2.576;              // two-sided 99 % of a normal difference
inline constexpr std::int64_t kDriftMinSamples = 40;  // shorter series are not checked

struct DriftCheck {
  bool checked = false;              // the series was long enough
  double first = 0.0, second = 0.0;  // means of the two halves
  double z = 0.0;                    // |second - first| over its standard error (inf: both halves flat, unequal)
  bool drifting = false;             // z > kDriftZ
  double systematic() const;         // the difference of the halves' means
  std::string note() const;          // "" unless drifting
};

// min_window: the halves' autocorrelation windows close no earlier (BootstrapOptions::reference).
DriftCheck split_half_drift(std::span<const double> x, std::int64_t min_window = 0);

}  // namespace thicken::analysis
