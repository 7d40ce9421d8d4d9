#pragma once
// A scene's run with everything `thicken run` writes: the output (/parameters, /timeseries,
// /analysis, the trajectory, /summary, /spectrum), its checkpoints, and the stop on
// run.target_error. The command parses its arguments and prints; this does the rest.
//
//   run::SceneRun r(run::start_run(scene, restart), fill_snapshot);
//   r.advance({&progress_line});
//   if (r.run().ending() != run::Ending::output_failure) { r.write_summary(); r.finish(); }
#include <initializer_list>
#include <optional>
#include <string>
#include <utility>

#include "analysis/run_summary.hpp"
#include "io/output_lock.hpp"
#include "io/run_output.hpp"
#include "run/analysis_handoff.hpp"
#include "run/check_dt.hpp"
#include "run/run.hpp"
#include "run/run_start.hpp"
#include "run/series_output.hpp"
#include "run/summary_output.hpp"
#include "run/trajectory_frames.hpp"

namespace thicken::run {

class SceneRun {
 public:
  // Takes the locks of the output, its checkpoint and the checkpoint's temporary (one writer per
  // file: another command's file there would be renamed over the checkpoint), then opens the output:
  // created (or overwritten), or the checkpoint's own reopened where the checkpoint left it.
  // fill: the engine's state as the analysis and the trajectory take it.
  SceneRun(RunStart start, SnapshotFill fill);

  // Runs the scene to its end, its target error or a failure (run().ending()). watchers: further
  // observers (a progress line), called before the run's own.
  void advance(std::initializer_list<Observer*> watchers = {});

  // After advance, unless the output failed: /summary with the time series' averages, the cost
  // and how the run ended.
  void write_summary();
  // Whether finish reruns a window at dt and at dt/2 (run.check_dt, when the run did not fail and
  // shears).
  bool checks_time_step() const;
  // Then: the time-step check, the clusters' summary and the sigma_xz spectrum; the output flushed
  // and checked to be the file opened still (IoError otherwise: what the run wrote is gone).
  void finish();

  const Scene& scene() const { return start_.scene; }
  const Simulation& sim() const { return start_.sim; }
  const Run& run() const { return run_; }
  const Series& series() const { return run_.series(); }
  bool restarted() const { return start_.restarted(); }
  // "completed" or "numerical failure: <why>", as /summary's status.
  std::string status() const;
  double wall_s() const { return cost_.wall_s; }  // set by write_summary
  double particle_steps_per_s() const { return cost_.particle_steps_per_s; }
  const std::optional<DtCheck>& dt_check() const { return dt_check_; }               // set by finish
  const std::optional<io::DtChoice>& dt_choice() const { return start_.dt_choice; }  // integrator.dt_error's
  const std::optional<analysis::RunSummary>& clusters() const { return clusters_; }
  std::optional<analysis::HandoffStats> analysis_stats() const;

 private:
  RunStart start_;
  io::OutputLock lock_, checkpoint_lock_, checkpoint_tmp_lock_;
  io::RunOutput out_;
  std::pair<std::uint64_t, std::uint64_t> identity_;  // of the file opened, checked at the end
  std::optional<AnalysisHandoff> analysis_;
  std::optional<TrajectoryFrames> trajectory_;
  SeriesOutput series_out_;
  Run run_;
  RunCost cost_;
  std::optional<DtCheck> dt_check_;
  std::optional<analysis::RunSummary> clusters_;
};

}  // namespace thicken::run
