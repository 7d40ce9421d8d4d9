#pragma once
#include <string>

#include "apps/sweep_slurm.hpp"

namespace thicken::app {

struct SweepOptions {
  std::string file;           // the sweep file
  bool dry_run = false;       // points, particle-steps and the expected wall time; runs nothing else
  bool status = false;        // what is done, running and left; runs nothing
  bool retry_failed = false;  // run the points that failed (exit 3) again
  bool quiet = false;
  bool summary = false;  // write the table (summary.csv, summary.h5) from the folder; runs nothing
  std::string point;     // run this point only (its index or name), no table: a Slurm task
  std::string merge;     // bring the finished points of this folder (the same sweep run elsewhere) here
  SlurmOptions slurm;    // --slurm: submit what is left as a Slurm job array instead of running it
};

// `thicken sweep`: exit 0 when every point is done, 3 when some failed (each reported), 2 bad input.
int sweep_command(const SweepOptions& opt);

}  // namespace thicken::app
