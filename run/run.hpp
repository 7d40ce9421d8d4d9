#pragma once
// The run loop: steps a simulation to the end of its run, sampling the stress into the time
// series, calling its observers (observer.hpp), asking its stop rules after every sample and, if
// asked, writing checkpoints. `thicken run` (scene_run.hpp), the time-step check and the installed
// example all run through it.
//
//   run::Run r(sim, run::make_cadence(scene, sim.physics()), scene.run.strain_min);
//   r.advance();
//   analysis::estimate_mean(r.series().late(r.series().eta_r));
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/simulation.hpp"
#include "io/dt_choice.hpp"
#include "run/cadence.hpp"
#include "run/observer.hpp"
#include "run/series.hpp"
#include "run/stop_rule.hpp"
#include "run/stress_sample.hpp"

namespace thicken::run {

// How the loop ended.
enum class Ending { strain, stop_rule, numerical_failure, output_failure };

class Run {
 public:
  // Steps sim from where it stands to cadence.total steps past `origin`, the step counted as 0 by
  // the cadence (0 for a run, restarted or not; the current step for a window run from a state).
  Run(Simulation& sim, const Cadence& cadence, double strain_min, std::uint64_t origin = 0);

  void observe(Observer& o) { observers_.push_back(&o); }
  void stop_when(StopRule rule) { rules_.push_back(std::move(rule)); }
  // A checkpoint every cadence.checkpoint steps, at the end and on a stop rule; wall_before: the
  // wall time of the parts of the run before this one; dt_choice: integrator.dt_error's, kept in each.
  void checkpoint_to(std::string path, std::string scene_toml, double wall_before,
                     std::optional<io::DtChoice> dt_choice = std::nullopt);
  // A restart: the sample in progress at its checkpoint, and (into its own output) the samples before.
  void continue_sample(const io::RunProgress& p) { sample_.restore(p); }
  void continue_series(io::SeriesRows rows) { series_.resume(std::move(rows)); }

  // Runs to the end or a stop rule. A NumericalError or an IoError while stepping ends the loop
  // (ending() says which, failure() its message); other exceptions are not caught.
  void advance();

  const Simulation& sim() const { return sim_; }
  const Cadence& cadence() const { return cadence_; }
  const Series& series() const { return series_; }
  std::uint64_t first_step() const { return first_; }  // where advance began, past the origin
  std::uint64_t last_step() const { return last_; }    // the last step made, past the origin
  double elapsed() const;  // seconds since advance began; after it, the loop's own (not the analysis' drain)
  Ending ending() const { return ending_; }
  bool failed() const { return ending_ == Ending::numerical_failure || ending_ == Ending::output_failure; }
  const std::string& failure() const { return failure_; }
  // What /summary's stopped_on says: strain, the stop rule's name, or failure.
  std::string stopped_on() const;

 private:
  void step(std::uint64_t k);
  bool sample();  // closes the sample; true when a stop rule holds
  void checkpoint();

  Simulation& sim_;
  Cadence cadence_;
  std::uint64_t origin_, first_ = 0, last_ = 0;
  Series series_;
  StressSample sample_;
  std::vector<Observer*> observers_;
  std::vector<StopRule> rules_;
  std::string checkpoint_path_, scene_toml_;  // path empty: no checkpoints
  double wall_before_ = 0;
  std::optional<io::DtChoice> dt_choice_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  double loop_seconds_ = -1;  // set when the loop ends
  Ending ending_ = Ending::strain;
  std::string stopped_by_, failure_;
};

}  // namespace thicken::run
