#include "run/check_dt.hpp"

#include <algorithm>

#include "analysis/mean_error.hpp"
#include "engine/errors.hpp"
#include "run/run.hpp"

namespace thicken::run {

namespace {

// Runs `window` from a copy of the state at time step dt, a sample of one step's stress every
// `every` steps of the window.
analysis::MeanEstimate run_window(Simulation sim, double dt, double window, int every) {
  if (dt != sim.dt()) sim.set_time_step(dt);
  Cadence c;
  c.total = sim.physics().steps_of(window);
  c.sample = static_cast<std::uint64_t>(every);
  c.stress = every;
  Run r(sim, c, 0.0, sim.steps());
  r.advance();
  if (r.failed()) throw NumericalError(r.failure());
  return analysis::estimate_mean(r.series().eta_r);  // the run summary's estimator
}

}  // namespace

DtCheck check_time_step(const Simulation& final_state, double window, int stress_every) {
  DtCheck c;
  c.window = window;
  const double dt = final_state.dt();
  const int every = std::max(1, stress_every);
  const analysis::MeanEstimate at_dt = run_window(final_state, dt, window, every);
  const analysis::MeanEstimate at_half = run_window(final_state, dt / 2, window, 2 * every);
  c.eta_dt = at_dt.mean, c.err_dt = at_dt.error;
  c.eta_half = at_half.mean, c.err_half = at_half.error;
  return c;
}

}  // namespace thicken::run
