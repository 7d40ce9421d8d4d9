#pragma once
// The deepest overlap of two spheres in a state, found afresh (a cell search of its own, not the
// state's pair list, which a damaged checkpoint may not match): the checkpoint reader refuses a state
// beyond the engine's overlap limit (engine/overlap_limit.hpp), which no run saves, so that a
// position moved onto another sphere is a corrupt checkpoint rather than "reduce integrator.dt".
#include <cstddef>
#include <cstdint>

#include "engine/particles.hpp"

namespace thicken::io {

struct DeepestOverlap {
  double depth = 0.0;                   // diameter - centre distance, in d (0 without a contact)
  std::int32_t tag_i = -1, tag_j = -1;  // the pair's particles
};

// Spheres of `diameter` in a cubic Lees-Edwards box of edge L at `strain` (positions wrapped).
DeepestOverlap deepest_overlap(const Particles& p, double L, double strain, double diameter);

}  // namespace thicken::io
