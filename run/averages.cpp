#include "run/averages.hpp"

#include <fmt/format.h>

namespace thicken::run {

analysis::MeanEstimate estimate(const Series& ser, const std::vector<double>& v, bool is_eta_r) {
  if (is_eta_r && !ser.eta_r_defined()) {
    analysis::MeanEstimate e;
    e.method = ser.by_time() ? kEtaRUndefined : kEtaRWithoutSolvent;
    return e;
  }
  analysis::MeanEstimate e = analysis::estimate_mean(ser.late(v));
  if (e.n == 0)
    e.method = fmt::format("no sample with {} > run.strain_min = {:g}: no average (run longer than strain_min)",
                           ser.axis(), ser.strain_min());
  return e;
}

ControlledFlow controlled_flow(const Series& ser, const Physics& ph) {
  ControlledFlow c;
  c.rate = estimate(ser, ser.rate);
  if (c.rate.n > 0 && c.rate.mean > 0) {
    c.eta_r = ph.stress_target / (ph.eta0 * c.rate.mean);
    c.eta_r_error = c.eta_r * c.rate.error / c.rate.mean;
  }
  return c;
}

double eta_r_total_offset(const Physics& ph, double phi) { return 1.0 + (ph.one_body_stresslet ? 0.0 : 2.5 * phi); }

}  // namespace thicken::run
