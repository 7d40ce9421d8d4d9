#pragma once
// Checkpoints (conventions.md): the whole SimulationState in its own HDF5 file, written to a
// temporary name and renamed, so a checkpoint on disk is always complete. A restart from it
// continues the run bit for bit (same particle order, pair list, springs, clock and noise counter).
#include <string>

#include "engine/simulation.hpp"

namespace thicken::io {

void write_checkpoint(const std::string& path, const SimulationState& st, const std::string& scene_toml);
// InputError naming the file and dataset if it is not a thicken checkpoint. scene_toml (if given)
// receives the resolved scene the checkpoint was written with.
SimulationState read_checkpoint(const std::string& path, std::string* scene_toml = nullptr);

}  // namespace thicken::io
