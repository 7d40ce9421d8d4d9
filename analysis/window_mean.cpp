#include "analysis/window_mean.hpp"

#include <stdexcept>
#include <vector>

namespace thicken::analysis {

MeanEstimate estimate_window(std::span<const double> strain, std::span<const double> v, const StrainWindow& w) {
  if (strain.size() != v.size()) throw std::invalid_argument("estimate_window: strain and values differ in length");
  std::vector<double> kept;
  for (std::size_t i = 0; i < v.size(); ++i)
    if (w.contains(strain[i])) kept.push_back(v[i]);
  return estimate_mean(kept);
}

}  // namespace thicken::analysis
