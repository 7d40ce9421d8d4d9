#include "run/run.hpp"

#include "engine/errors.hpp"
#include "run/stress_control.hpp"

namespace thicken::run {

Run::Run(Simulation& sim, const Cadence& cadence, double strain_min, std::uint64_t origin)
    : sim_(sim),
      cadence_(cadence),
      origin_(origin),
      series_(!(sim.physics().rate > 0) || sim.physics().stress_controlled(), strain_min,
              sim.physics().rate > 0 && sim.physics().eta0 > 0) {}

void Run::checkpoint_to(std::string path, std::string scene_toml, double wall_before,
                        std::optional<io::DtChoice> dt_choice) {
  if (!cadence_.checkpoint) return;
  checkpoint_path_ = std::move(path);
  scene_toml_ = std::move(scene_toml);
  wall_before_ = wall_before;
  dt_choice_ = std::move(dt_choice);
}

void Run::advance() {
  start_ = std::chrono::steady_clock::now();
  first_ = last_ = sim_.steps() - origin_;  // > 0 after a restart
  const bool checkpoints = !checkpoint_path_.empty();
  try {
    for (std::uint64_t k = first_ + 1; k <= cadence_.total; ++k) {
      step(k);
      last_ = k;
      for (Observer* o : observers_) o->stepped(*this, k);
      if (k % cadence_.sample == 0 && sample()) {
        if (checkpoints) checkpoint();
        break;
      }
      if (checkpoints && (k % cadence_.checkpoint == 0 || k == cadence_.total)) checkpoint();
      for (Observer* o : observers_) o->progressed(*this, k);
    }
  } catch (const NumericalError& e) {
    ending_ = Ending::numerical_failure;
    failure_ = e.what();
  } catch (const IoError& e) {
    // The output's disk is full or gone: nothing more can be written, and what was flushed (about
    // once a second and at each checkpoint) stays.
    ending_ = Ending::output_failure;
    failure_ = e.what();
  }
  loop_seconds_ = elapsed();
  if (ending_ != Ending::output_failure)
    for (Observer* o : observers_) o->finished();
}

void Run::step(std::uint64_t k) {
  const bool want = k % cadence_.sample == 0 || k % cadence_.stress == 0;
  bool virials = false;
  for (const Observer* o : observers_) virials = o->needs_virials(k) || virials;
  if (virials) sim_.request_particle_virials();  // its stress pass stores each pair's virial
  if (virials && !want) {  // a stress pass only for the virials: the sample's stress stays as it was
    StressByTerm unused;
    sim_.step(true, &unused);
  } else {
    sim_.step(want, sample_.sums());
  }
  sample_.stepped(sim_, want);
}

bool Run::sample() {
  const io::TimeSample s = sample_.close(sim_);
  for (Observer* o : observers_) o->sampled(*this, s);
  series_.add(s);
  const Physics& ph = sim_.physics();
  if (ph.stress_controlled())
    sim_.set_rate(
        next_rate(ph.rate, s.stress.total()[XZ], ph.stress_target, double(cadence_.sample) * ph.dt, ph.stress_tau));
  for (const StopRule& r : rules_)
    if (r.reached(series_)) {
      ending_ = Ending::stop_rule;
      stopped_by_ = r.name;
      return true;
    }
  return false;
}

// A checkpoint holds everything written so far: the observers sync (the analysis drained, the
// output flushed) first.
void Run::checkpoint() {
  io::RunProgress p;
  sample_.save(p);
  for (Observer* o : observers_) o->sync(p);
  p.timeseries_rows = static_cast<std::int64_t>(series_.size());
  p.last_strain = series_.last_strain();
  p.wall_s = wall_before_ + elapsed();
  p.dt_choice = dt_choice_;
  io::write_checkpoint(checkpoint_path_, sim_.save_state(), scene_toml_, &p);
}

double Run::elapsed() const {
  if (loop_seconds_ >= 0) return loop_seconds_;
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

std::string Run::stopped_on() const {
  switch (ending_) {
    case Ending::strain:
      return "strain";
    case Ending::stop_rule:
      return stopped_by_;
    default:
      return "failure";
  }
}

}  // namespace thicken::run
