#include "run/scene_run.hpp"

#include <fmt/format.h>
#include <omp.h>

#include <algorithm>
#include <array>

#include "engine/errors.hpp"
#include "io/resume.hpp"
#include "io/scene.hpp"
#include "run/run_files.hpp"
#include "run/stop_rule.hpp"

namespace thicken::run {

namespace {

analysis::AnalysisOptions analysis_options(const Scene& s) {
  analysis::AnalysisOptions o;
  o.k = s.analysis.k;
  o.slab_width = s.analysis.slab_width;
  o.criterion = analysis::parse_criterion(s.analysis.criterion);
  o.kcore = s.analysis.kcore;
  return o;
}

// Everything is validated: only now is the output file created (or overwritten, or reopened).
io::RunOutput open_output(const RunStart& s) {
  const Physics& ph = s.sim.physics();
  const std::array<bool, NTERMS> terms = {ph.contact,           ph.friction, ph.lubrication,
                                          ph.lubrication_noise, true,        ph.repulsion};
  const std::string& path = s.scene.output.file;
  if (s.resumes_output)
    return io::RunOutput(io::reopen_output(path, s.at_checkpoint), s.scene, terms, omp_get_max_threads());
  return io::RunOutput(path, s.scene, terms, omp_get_max_threads());
}

}  // namespace

SceneRun::SceneRun(RunStart start, SnapshotFill fill)
    : start_(std::move(start)),
      lock_(start_.scene.output.file),
      checkpoint_lock_(checkpoint_of(start_.scene.output.file)),
      checkpoint_tmp_lock_(checkpoint_of(start_.scene.output.file) + ".tmp"),
      out_(open_output(start_)),
      identity_(out_.file().identity()),
      series_out_(out_),
      run_(start_.sim, start_.cadence, start_.scene.run.strain_min) {
  const Cadence& cad = start_.cadence;
  if (cad.analysis)
    analysis_.emplace(out_.file(), analysis_options(scene()), static_cast<std::size_t>(scene().analysis.queue),
                      cad.analysis, fill, start_.resumes_output);
  if (cad.trajectory)
    trajectory_.emplace(out_.file(), sim().particles().size(), cad.trajectory, fill,
                        start_.resumes_output ? start_.at_checkpoint.trajectory_rows : 0);
  // An output continued from its checkpoint holds it already.
  if (start_.dt_choice && !start_.resumes_output)
    io::write_dt_choice(out_.file().group("dt_choice"), *start_.dt_choice);
}

void SceneRun::advance(std::initializer_list<Observer*> watchers) {
  for (Observer* w : watchers) run_.observe(*w);
  if (analysis_) run_.observe(*analysis_);
  if (trajectory_) run_.observe(*trajectory_);
  run_.observe(series_out_);  // last: it flushes what the others wrote into the file
  if (asks_targets(scene().run)) {
    DrainedResults results;
    if (analysis_) results = [this] { return std::span<const analysis::SampleResult>(analysis_->drained_results()); };
    run_.stop_when(target_error(scene().run, results));
  }
  const io::RunProgress& at = start_.at_checkpoint;
  if (restarted() && at.present) run_.continue_sample(at);
  if (start_.resumes_output) run_.continue_series(io::read_series(out_.file()));
  run_.checkpoint_to(checkpoint_of(scene().output.file), io::scene_to_toml(scene()),
                     start_.resumes_output ? at.wall_s : 0.0, start_.dt_choice);
  run_.advance();
}

std::string SceneRun::status() const {
  return run_.ending() == Ending::numerical_failure ? "numerical failure: " + run_.failure() : "completed";
}

void SceneRun::write_summary() {
  const double wall = run_.elapsed();  // the engine's time: the analysis drain is not counted
  cost_.particle_steps_per_s =
      double(run_.last_step() - run_.first_step()) * sim().particles().size() / std::max(wall, 1e-9);
  cost_.wall_s = (start_.resumes_output ? start_.at_checkpoint.wall_s : 0.0) + wall;  // all parts of the run
  cost_.steps = run_.last_step();
  write_series_summary(out_, series(), sim(), scene().system.phi, cost_, status());
  out_.summary().set_attr("stopped_on", run_.stopped_on());
  out_.summary().set_attr("strain_simulated", sim().strain());
  out_.summary().set_attr("target_error", scene().run.target_error);
  out_.summary().set_attr("target_R_error", scene().run.target_R_error);
  out_.summary().set_attr("target_P_error", scene().run.target_P_error);
  out_.summary().set_attr("target_S_error", scene().run.target_S_error);
  out_.summary().set_attr("target_k", static_cast<std::int64_t>(scene().run.target_k));
}

bool SceneRun::checks_time_step() const { return scene().run.check_dt && !run_.failed() && series().eta_r_defined(); }

void SceneRun::finish() {
  const Scene& s = scene();
  if (s.run.check_dt && !run_.failed() && !series().eta_r_defined()) {
    out_.summary().set_attr("check_dt_status",
                            std::string(series().by_time() ? "skipped: eta_r is undefined at rate 0"
                                                           : "skipped: eta_r is undefined without a solvent"));
  } else if (checks_time_step()) {
    try {
      dt_check_ = check_time_step(sim(), s.run.check_window, std::max(1, s.output.stress_every));
    } catch (const NumericalError& e) {
      out_.summary().set_attr("check_dt_status", std::string("numerical failure: ") + e.what());
    }
    if (dt_check_) write_dt_check(out_, *dt_check_);
  }
  if (analysis_) {
    clusters_ = analysis_->summarize(s.run.strain_min, series().by_time());
    const auto st = analysis_->stats();
    auto sum = out_.summary();
    sum.set_attr("analysis_snapshots", static_cast<std::int64_t>(analysis_->results().size()));  // all parts of the run
    sum.set_attr("analysis_waits", st.waits);
    sum.set_attr("analysis_wait_s", st.wait_seconds);
    sum.set_attr("analysis_work_s", st.work_seconds);
  }
  const double sample_interval = start_.cadence.sample * sim().physics().strain_per_step();
  write_sxz_spectrum(out_, series(), s.analysis.welch_segment, sample_interval);
  out_.flush();
  if (io::file_identity(s.output.file) != identity_)
    throw IoError(fmt::format(
        "{}: the output was removed or replaced by another program while the run wrote it: what "
        "the run wrote is not there{}",
        s.output.file, start_.cadence.checkpoint ? "; its last checkpoint is whole: run again with --restart" : ""));
}

std::optional<analysis::HandoffStats> SceneRun::analysis_stats() const {
  if (!analysis_) return std::nullopt;
  return analysis_->stats();
}

}  // namespace thicken::run
