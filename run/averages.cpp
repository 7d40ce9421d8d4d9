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

double eta_r_total_offset(const Physics& ph, double phi) { return 1.0 + (ph.one_body_stresslet ? 0.0 : 2.5 * phi); }

}  // namespace thicken::run
