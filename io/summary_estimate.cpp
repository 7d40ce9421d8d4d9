#include "io/summary_estimate.hpp"

namespace thicken::io {

void write_estimate(h5::Group& g, const std::string& name, const analysis::Estimate& e) {
  g.set_attr(name + "_mean", e.mean);
  g.set_attr(name + "_error", e.error);
  g.set_attr(name + "_samples", e.n);
  g.set_attr(name + "_block", e.block);
  g.set_attr(name + "_n_eff", e.n_eff);
  g.set_attr(name + "_method", e.method);
}

void write_summary_estimate(h5::Group& summary, const std::string& name, const analysis::MeanEstimate& e) {
  write_estimate(summary, name, e);
  summary.set_attr(name + "_tau_int", e.tau_int);
  summary.set_attr(name + "_converged", static_cast<std::int64_t>(e.converged));
}

}  // namespace thicken::io
