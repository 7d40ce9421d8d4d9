#pragma once
// The time-discretisation check of `run.check_dt` (issue 5): from the final state, the same window
// is run at dt and at dt/2 and <eta_r> compared. Their difference estimates the dt error of the
// run's average; each mean carries its blocking error, since the noise realisations differ.
#include "engine/simulation.hpp"

namespace thicken::run {

struct DtCheck {
  double window = 0;              // strain (or time)
  double eta_dt = 0, err_dt = 0;  // <eta_r> and its standard error at dt
  double eta_half = 0, err_half = 0;
  double difference() const { return eta_dt - eta_half; }
};

// eta_r sampled from one step's stress every stress_every steps at dt (every 2 stress_every at
// dt/2: the same strain interval). Throws NumericalError if either window blows up.
DtCheck check_time_step(const Simulation& final_state, double window, int stress_every);

}  // namespace thicken::run
