#pragma once
// A run's per-snapshot cluster series, for the block bootstrap of thicken fss (analysis/
// fss_points.hpp): R_k (0 or 1), P_k, S_k and S_max_k at the snapshots the run's averages used
// (strain > /analysis strain_min), and the block length of the run's own bootstrap of R_k.
#include <string>

#include "analysis/fss_points.hpp"

namespace thicken::io {

// Fills run.series and run.block from the output file `path`; false (run untouched) when the file
// cannot be opened or lacks the series or the averages of k (a point's file moved or damaged: the
// table's means then stand for it).
bool read_fss_series(const std::string& path, int k, analysis::FssRun& run);

}  // namespace thicken::io
