#pragma once
// A rule that ends a run before its last step, asked after every sample: run.target_error.
#include <functional>
#include <string>

#include "engine/params.hpp"
#include "run/series.hpp"

namespace thicken::run {

struct StopRule {
  std::string name;  // what /summary's stopped_on says
  std::function<bool(const Series&)> reached;
};

// run.target_error: the relative error of <eta_r> is at most the target (and the estimate has
// converged), checked every kTargetCheckEvery samples from strain_min + strain_window on.
inline constexpr std::size_t kTargetCheckEvery = 20;
StopRule target_error(const RunParams& run);

}  // namespace thicken::run
