#include "run/dt_shadow.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "engine/errors.hpp"
#include "run/run.hpp"

namespace thicken::run {

namespace {

// Runs kSegmentSamples samples of `per_sample` steps from sim's state, the stress of every step
// averaged into its sample: eta_r and the contacts per particle (at each sample) of each.
Figures segment(Simulation& sim, std::uint64_t per_sample) {
  Cadence c;
  c.total = per_sample * kSegmentSamples;
  c.sample = per_sample;
  c.stress = 1;
  Run r(sim, c, 0.0, sim.steps());
  r.advance();
  if (r.failed()) throw NumericalError(r.failure());
  return {r.series().eta_r, r.series().contacts};
}

// Shears `strain` without computing stresses.
void shear(Simulation& sim, double strain) {
  Cadence c;
  c.total = sim.physics().steps_of(strain);
  c.sample = std::max<std::uint64_t>(1, c.total);
  c.stress = std::numeric_limits<int>::max();
  Run r(sim, c, 0.0, sim.steps());
  r.advance();
  if (r.failed()) throw NumericalError(r.failure());
}

// The mean of v over all but its first kSegmentSettle values.
double compared_mean(const std::vector<double>& v) {
  double s = 0;
  for (std::size_t i = kSegmentSettle; i < v.size(); ++i) s += v[i];
  return s / static_cast<double>(v.size() - kSegmentSettle);
}

std::uint64_t steps_like(std::uint64_t steps, double dt_from, double dt_to) {
  return std::max<std::uint64_t>(1, std::llround(double(steps) * dt_from / dt_to));
}

}  // namespace

Shadow run_shadow(const Scene& scene, const InitialState& start, double dt_auto, const std::vector<double>& dts,
                  double window, double settle) {
  const auto t0 = std::chrono::steady_clock::now();
  Shadow out;
  for (const double dt : dts) out.candidates.push_back({dt, {}, ""});
  Scene own = scene;
  own.integrator.dt = dts.front();
  Simulation sheared(own, start);
  // The pairs' physics: the noise streams are drawn per step, so two steps would see different noise.
  Scene quiet = own;
  quiet.thermal.kT = 0;
  const Simulation paired(quiet, start);  // its state is replaced by the sheared run's for each pair
  const double n = static_cast<double>(start.x.size());
  // A multiple of 4 steps, so that dt_auto x 2 and x 4 sample exactly where dt_auto does.
  const double dt_strain = scene.flow.rate * dt_auto;
  const std::uint64_t per_sample =
      4 * std::max<std::uint64_t>(1, std::llround(window / (kShadowSegments * kSegmentSamples) / dt_strain / 4));
  out.sample_strain = double(per_sample) * dt_strain;
  auto count = [&](const Simulation& sim, std::uint64_t from) {
    out.particle_steps += static_cast<std::uint64_t>(double(sim.steps() - from) * n);
  };
  try {
    shear(sheared, settle);
    count(sheared, 0);
    for (int k = 0; k < kShadowSegments; ++k) {
      const SimulationState at = sheared.save_state();
      // A pair's run from the sheared state: its pending half kick closed at the sheared run's
      // step, the forces again without noise.
      auto pair_run = [&](double dt, std::uint64_t steps) {
        Simulation sim = paired;
        sim.restore_state(at);
        sim.set_time_step(dt);
        sim.refresh();
        const std::uint64_t from = sim.steps();
        const Figures f = segment(sim, steps);
        count(sim, from);
        return f;
      };
      const Figures ref = pair_run(dt_auto, per_sample);
      for (ShadowCandidate& c : out.candidates) {
        if (!c.failure.empty()) continue;
        try {
          const Figures f = pair_run(c.dt, steps_like(per_sample, dt_auto, c.dt));
          c.difference.eta_r.push_back(compared_mean(f.eta_r) - compared_mean(ref.eta_r));
          c.difference.contacts.push_back(compared_mean(f.contacts) - compared_mean(ref.contacts));
        } catch (const NumericalError& e) {
          c.failure = e.what();
        }
      }
      const std::uint64_t from = sheared.steps();
      const Figures f = segment(sheared, steps_like(per_sample, dt_auto, dts.front()));
      count(sheared, from);
      out.sheared.eta_r.insert(out.sheared.eta_r.end(), f.eta_r.begin(), f.eta_r.end());
      out.sheared.contacts.insert(out.sheared.contacts.end(), f.contacts.begin(), f.contacts.end());
    }
  } catch (const NumericalError& e) {
    out.failure = e.what();
  }
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace thicken::run
