#pragma once
// Where a scene's run starts: its initial state (a packing or a LAMMPS data file), or a checkpoint
// of the same physics (--restart), which continues into its own output when that file still is
// the run's (io/resume.hpp) and otherwise starts a new output at the checkpoint.
#include <string>

#include "engine/params.hpp"
#include "engine/simulation.hpp"
#include "io/checkpoint.hpp"
#include "run/cadence.hpp"

namespace thicken::run {

struct RunStart {
  Scene scene;
  std::string restart;            // the checkpoint it continues, or ""
  io::RunProgress at_checkpoint;  // the run loop's state the checkpoint recorded
  bool resumes_output = false;    // the restart continues into its own output
  Simulation sim;
  Cadence cadence;

  bool restarted() const { return !restart.empty(); }
};

// InputError when the checkpoint is not one of the scene's run, or when it is at the run's end but
// the output does not hold that run (then there is nothing to average).
RunStart start_run(const Scene& scene, const std::string& restart);

}  // namespace thicken::run
