#pragma once
// How far two frames of the same particles have gone apart: the RMS of each particle's distance
// between them, taken by the Lees-Edwards minimum image of the engine's box (engine/lees_edwards.hpp,
// through box_of), so that a particle that crossed the z boundary in one frame and not in the other
// counts the short way, the x offset included. Frames of two runs from one start at one time
// (bench/work_precision.py, thicken summary --reference).
#include "analysis/snapshot.hpp"

namespace thicken::analysis {

// Particles are matched by index. std::invalid_argument when the frames differ in particle count or
// box edges, or are at different strains (their offsets would differ); a's box is the one used.
double position_rms(const Snapshot& a, const Snapshot& b);

}  // namespace thicken::analysis
