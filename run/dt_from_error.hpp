#pragma once
// integrator.dt_error: the time step from its measured error rather than from a safety factor
// (docs/numerics.md "Time step from its error"). The ladder is dt_auto x 4 and x 2, each rung kept
// only below the stability bound (engine/physics.hpp stable_time_step); the paired shadow
// (dt_shadow.hpp) measures each against dt_auto. A rung is accepted when the biases of eta_r and of
// the contacts per particle, each with twice its error, stay below integrator.dt_error times the
// statistical error the run's average of that figure is expected to reach. The run takes the
// largest rung accepted with every smaller one, else dt_auto, and says which and why.
#include "engine/params.hpp"
#include "engine/simulation.hpp"
#include "io/dt_choice.hpp"

namespace thicken::run {

// The choice for a run of `scene` (integrator.dt_error > 0) from its start state.
io::DtChoice choose_time_step(const Scene& scene, const InitialState& start);

}  // namespace thicken::run
