#pragma once
// The sweep's combined table (docs/sweeps.md, /combined of summary.h5): points that differ only in
// system.seed are runs of one state point with independent noise, and become one row, each figure
// with an error combined by analysis/repeats.hpp. `thicken summary` combines runs the same way.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "io/sweep_summary.hpp"

namespace thicken::io {

// The key whose values are repeats of one state point (the packing and the noise).
inline constexpr const char* kSeedKey = "system.seed";

// Runs' figures (SweepRow::figures) as one: every column X with an X_error among the runs' columns
// as X and X_error (analysis::combine_repeats; a run without X is left out of it); N, L and dt,
// which seeds share, as their value when every run has the same, else NaN. The other columns
// (wall_s, max_overlap, eta_r_n_eff, ...) describe one run each and are not carried over.
Figures combine_runs(const std::vector<const Figures*>& runs);

struct CombinedRow {
  std::vector<std::string> points;  // the names of its points, in table order
  Figures values;                   // the grid keys but the seed
  std::int64_t seeds = 0;           // finished points (status ok) combined; 0: no figures
  Figures figures;                  // combine_runs of those points
};

// One row per set of grid-key values without kSeedKey, in the order the rows first have it.
std::vector<CombinedRow> combine_seeds(const std::vector<SweepRow>& rows);

}  // namespace thicken::io
