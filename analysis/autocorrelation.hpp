#pragma once
// Integrated autocorrelation time of a time series, for choosing bootstrap block lengths.
#include <span>

namespace thicken::analysis {

// tau_int = 1/2 + sum_{t=1}^{W} rho(t), in samples, with Sokal's automatic window: the smallest W
// with W >= c tau_int(W), c = 5 (A. Sokal, "Monte Carlo methods in statistical mechanics", 1996).
// A series without variance returns 0.5 (uncorrelated). Costs O(n W).
double integrated_autocorrelation_time(std::span<const double> x, double c = 5.0);

}  // namespace thicken::analysis
