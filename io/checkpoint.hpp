#pragma once
// Checkpoints (conventions.md): the whole SimulationState in its own HDF5 file, written to a
// temporary name and renamed, so a checkpoint on disk is always complete. A restart from it
// continues the run bit for bit (same particle order, pair list, springs, clock and noise counter).
#include <optional>
#include <string>

#include "engine/simulation.hpp"
#include "io/dt_choice.hpp"

namespace thicken::io {

// Where the run loop stood at the checkpoint, beyond the engine: the stress sample in progress and
// how many rows of each part of the output belonged to the run then. With it a restart continues
// into the same output file as if the run had never stopped (io/resume.hpp).
struct RunProgress {
  bool present = false;  // false: a checkpoint without it (the restart starts a new output)
  StressByTerm acc;      // the sample in progress: sums over acc_count steps
  std::int64_t acc_count = 0;
  double interval_overlap = 0;
  std::int64_t timeseries_rows = 0, analysis_rows = 0, trajectory_rows = 0;
  double last_strain = 0;             // /timeseries/strain of the last row (identifies the output)
  double wall_s = 0;                  // the engine's wall time so far, over every part of the run
  std::optional<DtChoice> dt_choice;  // integrator.dt_error's choice: a restart goes on at that step
};

void write_checkpoint(const std::string& path, const SimulationState& st, const std::string& scene_toml,
                      const RunProgress* progress = nullptr);
// InputError naming the file and dataset if it is not a thicken checkpoint, or holds a value no run
// writes (a negative step, a value that is not a finite number). scene_toml (if given)
// receives the resolved scene the checkpoint was written with, progress (if given) the run's.
SimulationState read_checkpoint(const std::string& path, std::string* scene_toml = nullptr,
                                RunProgress* progress = nullptr);

// InputError naming the file and the dataset or attribute when the state is not one its own run
// (`run`: the scene it was written with, its scene_toml) can have reached: as many particles as
// system.N, every one inside the box and no two at one position, a step within run.strain and a clock that agrees with
// it to the bit, a pair list and displacements within the skin. read_checkpoint checks what needs no scene: finite
// values, steps >= 0, consistent arrays.
void check_checkpoint_run(const std::string& path, const SimulationState& st, const Scene& run);

// A run with integrator.dt_error takes the step its checkpoint recorded, not a new measurement: sets
// run.integrator.dt_chosen from p, so that the scene's physics is the checkpoint's. InputError when
// the scene asks for the choice and the checkpoint holds none.
void adopt_dt_choice(const std::string& path, const RunProgress& p, Scene& run);

}  // namespace thicken::io
