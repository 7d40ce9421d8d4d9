#include "run/stop_rule.hpp"

#include <cmath>

#include "analysis/mean_error.hpp"

namespace thicken::run {

// By sample index, so that a resumed run stops where an uninterrupted one does.
StopRule target_error(const RunParams& run) {
  return {"target_error", [run](const Series& ser) {
            if (!(run.target_error > 0) || ser.by_time() || ser.size() % kTargetCheckEvery != 0) return false;
            if (ser.strain.back() < run.strain_min + run.strain_window) return false;
            const analysis::MeanEstimate e = analysis::estimate_mean(ser.late(ser.eta_r));
            return e.converged && e.mean != 0 && e.error <= run.target_error * std::abs(e.mean);
          }};
}

}  // namespace thicken::run
