#include "run/percolation_target.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "analysis/autocorrelation.hpp"
#include "analysis/run_summary.hpp"

namespace thicken::run {

double binomial_floor(double R, double n_eff) {
  if (!(n_eff > 0)) return 0.5;
  const double p = (R * n_eff + 0.5) / (n_eff + 1);
  return std::sqrt(p * (1 - p) / n_eff);
}

PercolationCheck check_percolation(std::span<const analysis::SampleResult> samples, const RunParams& run,
                                   bool by_time) {
  PercolationCheck c;
  c.asked = run.target_R_error > 0 || run.target_P_error > 0 || run.target_S_error > 0;
  if (!c.asked) return c;
  analysis::SummaryOptions o;
  o.strain_min = run.strain_min;
  o.by_time = by_time;
  o.resamples = 200;  // enough for an error to ~5 %, and cheap at every check
  const analysis::RunSummary rs = analysis::summarize(samples, o);
  const auto k = std::find_if(rs.kneighbour.begin(), rs.kneighbour.end(),
                              [&](const analysis::KSummary& s) { return s.k == run.target_k; });
  if (k == rs.kneighbour.end()) {
    c.why = fmt::format("no sample of k = {} in the window yet", run.target_k);
    return c;
  }
  std::vector<double> degree;
  for (const auto& s : samples)
    if ((by_time ? s.time : s.strain) > run.strain_min) degree.push_back(s.mean_degree);
  c.n_eff = analysis::autocorrelation_time(degree).n_eff();
  c.R = k->R.mean, c.P = k->P.mean, c.S = k->S.mean;
  c.R_error = std::max(k->R.error, binomial_floor(c.R, c.n_eff));
  c.P_error = k->P.error, c.S_error = k->S.error;
  // A saturated R has no window of its own: the network's decides.
  const bool saturated = k->R.error == 0;
  std::vector<std::string> missing;
  if (run.target_R_error > 0 && !(c.R_error <= run.target_R_error && (saturated || k->R.converged)))
    missing.push_back(fmt::format("R_{} {:.3g} +- {:.2g}", run.target_k, c.R, c.R_error));
  if (run.target_P_error > 0 && !(c.P_error <= run.target_P_error && k->P.converged))
    missing.push_back(fmt::format("P_{} {:.3g} +- {:.2g}", run.target_k, c.P, c.P_error));
  // S = 0 at every sample (no finite cluster beside the spanning one) is known as R = 1 is.
  const bool s_known =
      (c.S == 0 && c.S_error == 0) || (c.S > 0 && c.S_error <= run.target_S_error * c.S && k->S.converged);
  if (run.target_S_error > 0 && !s_known)
    missing.push_back(fmt::format("S_{} {:.3g} +- {:.2g}", run.target_k, c.S, c.S_error));
  for (const auto& m : missing) c.why += (c.why.empty() ? "" : ", ") + m;
  c.met = missing.empty();
  return c;
}

}  // namespace thicken::run
