#include "analysis/autocorrelation.hpp"

#include <cstddef>

namespace thicken::analysis {

double integrated_autocorrelation_time(std::span<const double> x, double c) {
  const std::size_t n = x.size();
  if (n < 2) return 0.5;
  double mean = 0;
  for (const double v : x) mean += v;
  mean /= double(n);
  double c0 = 0;
  for (const double v : x) c0 += (v - mean) * (v - mean);
  if (!(c0 > 0)) return 0.5;
  double tau = 0.5;
  for (std::size_t t = 1; t < n / 2; ++t) {
    double ct = 0;
    for (std::size_t i = 0; i + t < n; ++i) ct += (x[i] - mean) * (x[i + t] - mean);
    tau += ct / c0;  // the biased estimator (divides by n at every lag): smaller variance
    if (double(t) >= c * tau) break;
  }
  return tau < 0.5 ? 0.5 : tau;
}

}  // namespace thicken::analysis
