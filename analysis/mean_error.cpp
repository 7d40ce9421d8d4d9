#include "analysis/mean_error.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "analysis/drift.hpp"

namespace thicken::analysis {

std::string convergence_note(const AutocorrelationTime& a) {
  if (a.n < 2) return "not converged: run longer (fewer than 2 samples)";
  if (!a.window_closed)
    return fmt::format("not converged: run longer (the correlation time exceeds n / (2 c) = {:.3g} samples)",
                       double(a.n) / (2.0 * kSokalWindow));
  if (a.n_eff() < kMinEffectiveSamples)
    return fmt::format("not converged: run longer (n_eff {:.3g} < {:g})", a.n_eff(), kMinEffectiveSamples);
  return "";
}

MeanEstimate estimate_mean(std::span<const double> x) {
  MeanEstimate e;
  e.n = static_cast<std::int64_t>(x.size());
  if (x.empty()) {
    e.method = "no samples";
    return e;
  }
  if (x.size() == 1) {
    e.mean = x[0];
    e.n_eff = 1.0;
    e.method = "one sample: no error; not converged: run longer";
    return e;
  }
  const AutocorrelationTime a = autocorrelation_time(x);
  double sum = 0;
  for (const double v : x) sum += v;
  e.mean = sum / double(x.size());
  e.error = std::sqrt(a.variance_of_mean);
  e.block = a.window;
  e.tau_int = a.tau_int;
  e.n_eff = a.n_eff();
  const std::string note = convergence_note(a);
  e.converged = note.empty();
  e.method = fmt::format(
      "autocorrelation time (Sokal window c = {:g}, W = {} samples, Wolff bias correction): "
      "tau_int {:.3g} samples, n_eff {:.3g}, error uncertain by {:.0f} %",
      kSokalWindow, a.window, a.tau_int, e.n_eff, 100.0 * a.relative_error());
  if (!e.converged) e.method += "; " + note;
  const DriftCheck d = split_half_drift(x);
  if (d.drifting) {
    e.error = std::max(e.error, d.systematic());
    e.converged = false;
    e.method += "; " + d.note();
  }
  return e;
}

}  // namespace thicken::analysis
