#include "run/stop_rule.hpp"

#include <cmath>

#include "analysis/mean_error.hpp"
#include "run/percolation_target.hpp"

namespace thicken::run {

bool asks_targets(const RunParams& run) {
  return run.target_error > 0 || run.target_R_error > 0 || run.target_P_error > 0 || run.target_S_error > 0;
}

// By sample index, so that a resumed run stops where an uninterrupted one does.
StopRule target_error(const RunParams& run, DrainedResults results) {
  return {"target_error", [run, results](const Series& ser) {
            if (!asks_targets(run) || ser.by_time() || ser.size() % kTargetCheckEvery != 0) return false;
            if (ser.strain.back() < run.strain_min + run.strain_window) return false;
            if (run.target_error > 0) {
              const analysis::MeanEstimate e = analysis::estimate_mean(ser.late(ser.eta_r));
              if (!(e.converged && e.mean != 0 && e.error <= run.target_error * std::abs(e.mean))) return false;
            }
            const bool percolation = run.target_R_error > 0 || run.target_P_error > 0 || run.target_S_error > 0;
            return !percolation || (results && check_percolation(results(), run, ser.by_time()).met);
          }};
}

}  // namespace thicken::run
