#pragma once
// `thicken sweep SWEEP --slurm` (docs/sweeps.md "On a cluster (Slurm)"): the points not yet done
// as one Slurm job array, task i running `thicken sweep SWEEP --point i`, and a job after it that
// merges the table. Writes the scripts into <output>/slurm/ and submits them with sbatch.
#include <cstddef>
#include <string>
#include <vector>

#include "io/sweep_file.hpp"

namespace thicken::app {

struct SlurmOptions {
  bool enabled = false;
  std::string partition, time, account;  // empty: the cluster's defaults
  std::vector<std::string> sbatch;       // further sbatch options ("--qos=long")
};

// Submits `todo` (indices into `points`), each task running `exe` with `threads` cpus; with
// `dry_run` writes and prints the scripts only.
// Exit code: 0 submitted (or nothing left), 1 when sbatch fails (its message on stderr).
int submit_sweep(const io::SweepSpec& spec, const std::vector<io::SweepPoint>& points,
                 const std::vector<std::size_t>& todo, const SlurmOptions& opt, const std::string& exe, int threads,
                 bool retry_failed, bool dry_run);

}  // namespace thicken::app
