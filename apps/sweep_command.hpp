#pragma once
#include <string>

namespace thicken::app {

struct SweepOptions {
  std::string file;          // the sweep file
  bool dry_run = false;      // points, particle-steps and the expected wall time; runs nothing else
  bool status = false;       // what is done, running and left; runs nothing
  bool retry_failed = false; // run the points that failed (exit 3) again
  bool quiet = false;
};

// `thicken sweep`: exit 0 when every point is done, 3 when some failed (each reported), 2 bad input.
int sweep_command(const SweepOptions& opt);

}  // namespace thicken::app
