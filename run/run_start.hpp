#pragma once
// Where a scene's run starts: its initial state (a packing or a LAMMPS data file), or a checkpoint
// of the same physics (--restart), which continues into its own output when that file still is
// the run's (io/resume.hpp) and otherwise starts a new output at the checkpoint.
#include <optional>
#include <string>

#include "engine/params.hpp"
#include "engine/simulation.hpp"
#include "io/checkpoint.hpp"
#include "io/dt_choice.hpp"
#include "run/cadence.hpp"

namespace thicken::run {

struct RunStart {
  Scene scene;                    // with integrator.dt_chosen set when integrator.dt_error chose the step
  std::string restart;            // the checkpoint it continues, or ""
  io::RunProgress at_checkpoint;  // the run loop's state the checkpoint recorded
  bool resumes_output = false;    // the restart continues into its own output
  Simulation sim;
  Cadence cadence;
  std::optional<io::DtChoice> dt_choice;  // measured at the start, or the checkpoint's

  bool restarted() const { return !restart.empty(); }
};

// InputError when the checkpoint is not one of the scene's run, or when it is at the run's end but
// the output does not hold that run (then there is nothing to average). A new run with
// integrator.dt_error measures its step from the start state first (dt_from_error.hpp).
RunStart start_run(const Scene& scene, const std::string& restart);

}  // namespace thicken::run
