#pragma once
// One time-series mean in /summary (docs/outputs.md): <name>_mean, _error, _samples, _block,
// _tau_int, _n_eff, _converged and _method, as analysis::estimate_mean gives them. thicken run
// (eta_r, sigma_xz, N1, N2, mean_contacts) and thicken analyze (mean_contacts, and the LAMMPS
// peer's eta_r with --stress-log) write them alike, so that one reader reads both engines.
#include <string>

#include "analysis/mean_error.hpp"
#include "io/h5.hpp"

namespace thicken::io {

void write_summary_estimate(h5::Group& summary, const std::string& name, const analysis::MeanEstimate& e);

}  // namespace thicken::io
