#include "io/summary_estimate.hpp"

namespace thicken::io {

void write_summary_estimate(h5::Group& summary, const std::string& name, const analysis::MeanEstimate& e) {
  summary.set_attr(name + "_mean", e.mean);
  summary.set_attr(name + "_error", e.error);
  summary.set_attr(name + "_samples", e.n);
  summary.set_attr(name + "_block", e.block);
  summary.set_attr(name + "_tau_int", e.tau_int);
  summary.set_attr(name + "_n_eff", e.n_eff);
  summary.set_attr(name + "_converged", static_cast<std::int64_t>(e.converged));
  summary.set_attr(name + "_method", e.method);
}

}  // namespace thicken::io
