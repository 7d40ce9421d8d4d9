#pragma once
#include <string>
#include <vector>

namespace thicken::app {

struct SummaryCommandOptions {
  std::vector<std::string> files;  // outputs of thicken run or thicken analyze
  bool json = false;
};

// `thicken summary`: eta_r, contacts per particle and R_k, each with its error, of one run from its
// /summary and /analysis (io::read_run_figures), or of several runs of one point (files whose scenes
// differ only in system.seed) and their combination by the rule of the sweep's combined table
// (io::combine_runs, analysis/repeats.hpp). Text, or JSON with --json.
int summary_command(const SummaryCommandOptions& opt);

}  // namespace thicken::app
