#pragma once
// When things happen in a run, in steps. Every interval of the scene (a strain, or a time without
// shear) becomes a whole number of steps, so that a run and its restarts agree on every step.
#include <cstdint>

#include "engine/params.hpp"
#include "engine/physics.hpp"

namespace thicken::run {

struct Cadence {
  std::uint64_t total = 0, sample = 1, analysis = 0, trajectory = 0, checkpoint = 0;  // 0: not at all
  int stress = 1;  // a stress pass every `stress` steps besides the sample's own
};

Cadence make_cadence(const Scene& s, const Physics& ph);

}  // namespace thicken::run
