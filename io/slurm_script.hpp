#pragma once
// The Slurm batch scripts of `thicken sweep --slurm` (docs/sweeps.md "On a cluster (Slurm)"): one
// job array whose task i runs `thicken sweep SWEEP --point i`, the local sweep's own per-point
// path with its markers and checkpoints, and one job, after the array, that merges the table
// (`thicken sweep SWEEP --summary`). Only the text; apps/sweep_slurm.cpp writes and submits it.
#include <cstddef>
#include <string>
#include <vector>

namespace thicken::io {

struct SlurmJob {
  std::string name;                      // --job-name
  std::string exe;                       // the thicken executable, absolute
  std::string sweep;                     // the sweep file, absolute
  std::string log_dir;                   // where Slurm writes each task's stdout and stderr
  std::vector<std::size_t> points;       // array indices: the sweep's point indices to run
  int cpus_per_task = 1;                 // the sweep's threads
  std::string partition, time, account;  // empty: the cluster's defaults
  std::vector<std::string> sbatch;       // further sbatch options, each "--key=value" or "--flag"
  bool retry_failed = false;             // tasks run failed points again
};

// "0-3,5,7-8": the indices, sorted and unique, as Slurm's --array list.
std::string slurm_array_list(std::vector<std::size_t> indices);

// The array's script; the job after it gets `--dependency` on the command line instead.
// InputError for an option Slurm would misread (empty, a newline, no leading "--").
std::string slurm_array_script(const SlurmJob& job);
// The merge job's script (one CPU, a few minutes).
std::string slurm_summary_script(const SlurmJob& job);

// `s` as one word for bash: single quotes, with ' written as '\''.
std::string shell_quote(const std::string& s);

}  // namespace thicken::io
