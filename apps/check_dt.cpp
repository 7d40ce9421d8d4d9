#include "apps/check_dt.hpp"

#include <vector>

#include "analysis/mean_error.hpp"

namespace thicken::app {

namespace {

// Runs `window` from a copy of the state at time step dt; eta_r sampled every stress_every steps
// (scaled so both runs sample at the same strain interval).
void run_window(Simulation sim, double dt, double window, int stress_every, double& mean, double& error) {
  if (dt != sim.dt()) sim.set_time_step(dt);
  const Physics& ph = sim.physics();
  const std::uint64_t steps = ph.steps_of(window);
  std::vector<double> eta;
  for (std::uint64_t k = 1; k <= steps; ++k) {
    const bool want = k % stress_every == 0;
    StressByTerm s;
    sim.step(want, &s);
    if (want) eta.push_back(ph.eta_r(s.total()[XZ]));
  }
  const analysis::MeanEstimate e = analysis::estimate_mean(eta);  // the run summary's estimator
  mean = e.mean;
  error = e.error;
}

}  // namespace

DtCheck check_time_step(const Simulation& final_state, double window, int stress_every) {
  DtCheck c;
  c.window = window;
  const double dt = final_state.dt();
  const int every = std::max(1, stress_every);
  run_window(final_state, dt, window, every, c.eta_dt, c.err_dt);
  run_window(final_state, dt / 2, window, 2 * every, c.eta_half, c.err_half);
  return c;
}

}  // namespace thicken::app
