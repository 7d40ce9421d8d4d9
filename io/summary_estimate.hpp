#pragma once
// An estimate as attributes (docs/outputs.md): <name>_mean, _error, _samples, _block, _n_eff and
// _method, as every average of an output has them (the cluster figures of /analysis/k<K> too); a
// time-series mean in /summary adds _tau_int and _converged, as analysis::estimate_mean gives them.
// thicken run (eta_r, sigma_xz, N1, N2, mean_contacts) and thicken analyze (mean_contacts, and the
// LAMMPS peer's eta_r with --stress-log) write them alike, so that one reader reads both engines.
#include <string>

#include "analysis/mean_error.hpp"
#include "io/h5.hpp"

namespace thicken::io {

void write_estimate(h5::Group& g, const std::string& name, const analysis::Estimate& e);
void write_summary_estimate(h5::Group& summary, const std::string& name, const analysis::MeanEstimate& e);

}  // namespace thicken::io
