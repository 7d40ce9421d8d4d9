#pragma once
#include "run/scene_run.hpp"

namespace thicken::app {
// What `thicken run` says at the end: the failure (stderr, exit 3) or the summary of the averages,
// the clusters, the time-step check, the solver and the cost (stdout, exit 0). Returns the code.
int report_run(const run::SceneRun& r);
}  // namespace thicken::app
