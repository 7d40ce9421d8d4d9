#pragma once
// The sweep's table (docs/sweeps.md): one row per state point, read from the point's own output
// file (its /summary and /analysis attributes), written as CSV and HDF5 side by side.
#include <string>
#include <utility>
#include <vector>

#include "io/sweep_file.hpp"

namespace thicken::io {

struct SweepRow {
  std::string name, status;  // status: ok, failed, interrupted, not run
  std::vector<std::pair<std::string, double>> values;  // the grid keys (columns "flow.rate", ...)
  std::vector<std::pair<std::string, double>> figures;  // "eta_r", "eta_r_error", ... in column order
  std::string stopped_on;  // "strain", "target_error", "" if not finished
};

// The row of a point; `status` as given. With an output file (a finished point) its figures, and an
// InputError naming the file when it is missing or cannot be read; without one ("") none.
SweepRow read_point_row(const SweepPoint& p, const std::string& output, const std::string& status);

// CSV (header line, one line per row) and HDF5 (/points/<column> datasets, /points attributes
// name, status, stopped_on: newline-separated, in row order). Rows may differ in their figures
// (a failed point has none): columns are the union, missing values empty (CSV) or nan (HDF5).
void write_sweep_table(const std::vector<SweepRow>& rows, const std::string& csv, const std::string& h5);

}  // namespace thicken::io
