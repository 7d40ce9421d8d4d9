#pragma once
#include "engine/params.hpp"
#include "engine/simulation.hpp"

namespace thicken::run {
// The scene's starting configuration: the built-in packing generator or a LAMMPS data file.
InitialState make_initial_state(const Scene& scene);
}  // namespace thicken::run
