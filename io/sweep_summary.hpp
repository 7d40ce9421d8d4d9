#pragma once
// The sweep's table (docs/sweeps.md): one row per state point, read from the point's own output
// file (its /summary and /analysis attributes), written as CSV and HDF5 side by side, with the
// combined table of its seeds (io/sweep_combined.hpp).
#include <string>
#include <utility>
#include <vector>

#include "io/h5.hpp"
#include "io/sweep_file.hpp"

namespace thicken::io {

using Figures = std::vector<std::pair<std::string, double>>;  // (column, value) in column order

struct SweepRow {
  std::string name, status;  // status: ok, failed, interrupted, not run
  Figures values;            // the grid keys (columns "flow.rate", ...)
  Figures figures;           // "eta_r", "eta_r_error", ... in column order
  std::string stopped_on;    // "strain", "target_error", "" if not finished
};

// The figures of one output file, a `thicken run`'s or a `thicken analyze`'s: eta_r, eta_r_total,
// sigma_xz, mean_contacts, N1, N2 with errors, ... from /summary, R_k, P_k, S_k, S_max_k with errors
// and R_k_n_eff (R_k's independent snapshots) from /analysis/k<K>; NaN for what the file lacks (an
// analyze output has no N1; an output of an older thicken has no R_n_eff, and R_k_n_eff is then
// computed from its snapshot series, io/snapshot_n_eff.hpp); none at all when it has no /summary.
Figures read_run_figures(const h5::File& f);

// The row of a point; `status` as given. With an output file (a finished point) its figures, and an
// InputError naming the file when it is missing or cannot be read; without one ("") none.
SweepRow read_point_row(const SweepPoint& p, const std::string& output, const std::string& status);

// CSV (header line, one line per row) and HDF5 (/points/<column> datasets, /points attributes
// name, status, stopped_on: newline-separated, in row order). Rows may differ in their figures
// (a failed point has none): columns are the union, missing values empty (CSV) or nan (HDF5).
// The same HDF5 file gets the combined table (combine_seeds) as /combined/<column>, with the
// attribute points (each row's point names, space-separated); `combined_csv`, when given, gets it
// as CSV.
void write_sweep_table(const std::vector<SweepRow>& rows, const std::string& csv, const std::string& h5,
                       const std::string& combined_csv = "");

}  // namespace thicken::io
