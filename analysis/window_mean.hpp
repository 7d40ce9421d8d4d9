#pragma once
// The mean of a time series over a strain window by the estimator of every time-series average
// (mean_error.hpp): thicken summary's --strain-min and --strain-max, over a run's series or over the
// rows of the LAMMPS peer's log. The window excludes its lower end, as run.strain_min does.
#include <cmath>
#include <span>

#include "analysis/mean_error.hpp"

namespace thicken::analysis {

struct StrainWindow {
  double lo = -INFINITY, hi = INFINITY;
  bool contains(double strain) const { return strain > lo && strain <= hi; }
};

// estimate_mean of the values v[i] whose strain[i] lies in w (n = 0 when none does); strain and v
// have one length.
MeanEstimate estimate_window(std::span<const double> strain, std::span<const double> v, const StrainWindow& w);

}  // namespace thicken::analysis
