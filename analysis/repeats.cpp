#include "analysis/repeats.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace thicken::analysis {

Estimate combine_repeats(std::span<const double> values, std::span<const double> errors) {
  if (values.size() != errors.size())
    throw std::invalid_argument(fmt::format("combine_repeats: {} values but {} errors", values.size(), errors.size()));
  std::vector<double> v, e;
  for (std::size_t i = 0; i < values.size(); ++i)
    if (std::isfinite(values[i]) && std::isfinite(errors[i]) && errors[i] >= 0)
      v.push_back(values[i]), e.push_back(errors[i]);
  Estimate out;
  out.n = static_cast<std::int64_t>(v.size());
  if (v.empty()) {
    out.mean = out.error = NAN;
    out.method = "no run with a finite value and error";
    return out;
  }
  if (v.size() == 1) {
    out.mean = v[0], out.error = e[0];
    out.method = "one run";
    return out;
  }
  const double n = double(v.size());
  double m = 0, s2 = 0;
  for (const double x : v) m += x / n;
  for (const double x : v) s2 += (x - m) * (x - m);
  const double spread = std::sqrt(s2 / (n - 1) / n);
  double mean = m, propagated = 0;
  const bool weighted = std::all_of(e.begin(), e.end(), [](double x) { return x > 0; });
  if (weighted) {
    double sw = 0, swx = 0;
    for (std::size_t i = 0; i < v.size(); ++i) {
      const double w = 1.0 / (e[i] * e[i]);
      sw += w, swx += w * v[i];
    }
    mean = swx / sw, propagated = std::sqrt(1.0 / sw);
  } else {
    double se2 = 0;
    for (const double x : e) se2 += x * x;
    propagated = std::sqrt(se2) / n;
  }
  out.mean = mean;
  out.error = std::max(propagated, spread);
  out.method = fmt::format("{} of {} runs, error {}", weighted ? "weighted mean" : "plain mean (an error of 0)",
                           v.size(), spread > propagated ? "the runs' spread sd/sqrt(n)" : "propagated");
  return out;
}

}  // namespace thicken::analysis
