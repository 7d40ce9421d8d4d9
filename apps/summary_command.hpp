#pragma once
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace thicken::app {

struct SummaryCommandOptions {
  std::vector<std::string> files;  // outputs of thicken run or thicken analyze
  std::string stress_log;          // or, alone, a LAMMPS peer's log (apps/peer_eta.hpp)
  double rate = 0, eta0 = 1;       // its strain = rate * time and eta_r = sxz / (eta0 rate)
  bool rate_given = false, eta0_given = false;
  // The window of the time-series figures, strain_min < strain <= strain_max; not given: the run's
  // own (run.strain_min to the end), a log's every row.
  double strain_min = 0, strain_max = INFINITY;
  bool strain_min_given = false, strain_max_given = false;
  std::string reference;    // a thicken output with a trajectory: each run's position RMS from it
  std::int64_t frame = -1;  // the frame compared, of both (< 0 counts from the end)
  bool frame_given = false;
  bool json = false;
};

// `thicken summary`: eta_r, contacts per particle and R_k, each with its error, of one run from its
// /summary and /analysis (io::read_run_figures), or of several runs of one point (files whose scenes
// differ only in system.seed) and their combination by the rule of the sweep's combined table
// (io::combine_runs, analysis/repeats.hpp). With --strain-min or --strain-max, eta_r and contacts
// per particle over that window of /timeseries (io/window_figures.hpp; R_k are left out: they are
// /analysis's averages over the run's own window). With --stress-log, the peer's eta_r from its log
// by the same estimator. With --reference, each run's RMS position difference from the reference
// at one frame (analysis/position_rms.hpp). Text, or JSON with --json.
int summary_command(const SummaryCommandOptions& opt);

}  // namespace thicken::app
