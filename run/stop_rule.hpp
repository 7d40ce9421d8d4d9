#pragma once
// A rule that ends a run before its last step, asked after every sample: run.target_error (eta_r)
// and the percolation targets (run.target_R_error, target_P_error, target_S_error; run/
// percolation_target.hpp). Every target asked must hold at the same check.
#include <functional>
#include <span>
#include <string>

#include "analysis/results.hpp"
#include "engine/params.hpp"
#include "run/series.hpp"

namespace thicken::run {

struct StopRule {
  std::string name;  // what /summary's stopped_on says
  std::function<bool(const Series&)> reached;
};

// The in-situ analysis' results up to the current step, every one of them: the results of a
// snapshot still in the analysis thread are waited for, so that the rule's answer depends on the
// run's state only, not on how far the thread has got (a resumed run stops where an uninterrupted
// one does).
using DrainedResults = std::function<std::span<const analysis::SampleResult>()>;

// run.target_error: the relative error of <eta_r> is at most the target (and the estimate has
// converged); with percolation targets, those hold too (results gives the analysis'). Checked every
// kTargetCheckEvery samples from strain_min + strain_window on.
inline constexpr std::size_t kTargetCheckEvery = 20;
bool asks_targets(const RunParams& run);
StopRule target_error(const RunParams& run, DrainedResults results = {});

}  // namespace thicken::run
