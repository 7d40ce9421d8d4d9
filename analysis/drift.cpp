#include "analysis/drift.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>

#include "analysis/autocorrelation.hpp"

namespace thicken::analysis {

double DriftCheck::systematic() const { return std::abs(second - first); }

std::string DriftCheck::note() const {
  if (!drifting) return "";
  return fmt::format(
      "not converged: drifts (the halves' means {:.4g} and {:.4g} differ by {:.3g} standard errors; "
      "error at least their difference): run longer or raise run.strain_min",
      first, second, z);
}

DriftCheck split_half_drift(std::span<const double> x, std::int64_t min_window) {
  DriftCheck d;
  if (static_cast<std::int64_t>(x.size()) < kDriftMinSamples) return d;
  d.checked = true;
  const std::size_t h = x.size() / 2;
  const std::span<const double> a = x.first(h), b = x.subspan(x.size() - h);
  double sa = 0, sb = 0;
  for (const double v : a) sa += v;
  for (const double v : b) sb += v;
  d.first = sa / double(h);
  d.second = sb / double(h);
  const double var = autocorrelation_time(a, kSokalWindow, min_window).variance_of_mean +
                     autocorrelation_time(b, kSokalWindow, min_window).variance_of_mean;
  const double diff = std::abs(d.second - d.first);
  d.z = var > 0 ? diff / std::sqrt(var) : (diff > 0 ? std::numeric_limits<double>::infinity() : 0.0);
  d.drifting = d.z > kDriftZ;
  return d;
}

}  // namespace thicken::analysis
