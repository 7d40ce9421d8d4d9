#pragma once
// Overlap beyond which the state is no longer a suspension of stiff spheres (the paper: < 3 %): a
// run that reaches it stops with a numerical failure, so no state a run saves goes beyond it.
namespace thicken {

inline constexpr double kOverlapLimit = 0.25;  // in diameters

}  // namespace thicken
