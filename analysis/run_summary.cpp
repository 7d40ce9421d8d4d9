#include "analysis/run_summary.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

namespace thicken::analysis {

namespace {

Estimate estimate(const std::vector<double>& series, const BootstrapOptions& bo) {
  const BootstrapResult b = block_bootstrap_mean(series, bo);
  Estimate e;
  e.mean = b.mean;
  e.error = b.error;
  e.n = static_cast<std::int64_t>(series.size());
  e.block = b.block;
  e.n_eff = independent_samples(b.tau, bo.reference);
  e.method = b.method();
  e.converged = b.converged() && !b.drift.drifting;
  if (!(b.tau.variance > 0) && bo.reference.n > 1)
    e.method += fmt::format("; no variance: n_eff {:.3g} from the contact network's tau_int", e.n_eff);
  return e;
}

std::vector<KSummary> summarize_set(const std::vector<const SampleResult*>& used,
                                    std::vector<KResult> SampleResult::*set, const BootstrapOptions& bo) {
  std::vector<KSummary> out;
  if (used.empty()) return out;
  const std::size_t nk = (used.front()->*set).size();
  std::vector<double> v(used.size());
  auto series = [&](std::size_t q, const std::function<double(const KResult&)>& f) {
    for (std::size_t s = 0; s < used.size(); ++s) {
      const std::vector<KResult>& ks = used[s]->*set;
      v[s] = q < ks.size() ? f(ks[q]) : 0.0;
    }
    return estimate(v, bo);
  };
  for (std::size_t q = 0; q < nk; ++q) {
    KSummary k;
    k.k = (used.front()->*set)[q].k;
    k.R = series(q, [](const KResult& r) { return r.percolating ? 1.0 : 0.0; });
    k.R_slab = series(q, [](const KResult& r) { return r.percolating_slab ? 1.0 : 0.0; });
    k.R_wrap = series(q, [](const KResult& r) { return r.percolating_wrap ? 1.0 : 0.0; });
    k.P = series(q, [](const KResult& r) { return r.P; });
    k.P_k = series(q, [](const KResult& r) { return r.P_k; });
    k.S = series(q, [](const KResult& r) { return r.S; });
    k.S_max = series(q, [](const KResult& r) { return double(r.S_max); });
    k.n_kparticles = series(q, [](const KResult& r) { return double(r.n_kparticles); });
    out.push_back(std::move(k));
  }
  return out;
}

}  // namespace

double independent_samples(const AutocorrelationTime& own, const AutocorrelationTime& reference) {
  if (own.variance > 0 || reference.n < 2) return own.n_eff();
  return double(own.n) / (2.0 * reference.tau_int);
}

RunSummary summarize(std::span<const SampleResult> samples, const SummaryOptions& o) {
  RunSummary rs;
  rs.strain_min = o.strain_min;
  rs.criterion = o.criterion == Criterion::slab ? "slab" : "wrap";
  // without shear the window is in time (the scene's strain-valued keys are read as times)
  auto at = [&](const SampleResult& s) { return o.by_time ? s.time : s.strain; };
  std::vector<const SampleResult*> used;
  for (const SampleResult& s : samples)
    if (at(s) > o.strain_min) used.push_back(&s);
  std::stable_sort(used.begin(), used.end(),
                   [&](const SampleResult* a, const SampleResult* b) { return at(*a) < at(*b); });
  rs.n_samples = static_cast<std::int64_t>(used.size());
  BootstrapOptions bo;
  bo.resamples = o.resamples;
  bo.seed = o.seed;
  if (o.block_strain > 0 && used.size() >= 2) {
    std::vector<double> steps;
    for (std::size_t i = 1; i < used.size(); ++i) steps.push_back(at(*used[i]) - at(*used[i - 1]));
    std::nth_element(steps.begin(), steps.begin() + steps.size() / 2, steps.end());
    const double step = steps[steps.size() / 2];
    bo.block = step > 0 ? std::max<std::int64_t>(1, std::llround(o.block_strain / step)) : 1;
  }
  // the cluster figures are functionals of the contact network: its correlation bounds theirs
  std::vector<double> degree;
  for (const SampleResult* s : used) degree.push_back(s->mean_degree);
  bo.reference = autocorrelation_time(degree);
  rs.kneighbour = summarize_set(used, &SampleResult::kneighbour, bo);
  rs.kcore = summarize_set(used, &SampleResult::kcore, bo);
  return rs;
}

}  // namespace thicken::analysis
