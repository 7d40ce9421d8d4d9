#pragma once
// R_k's independent snapshots for an output whose /analysis/k<K> lacks R_n_eff (a thicken before it
// wrote them), so that its sweep table still gets R_k_n_eff (io/sweep_summary.hpp).
#include <string>

#include "io/h5.hpp"

namespace thicken::io {

// From the snapshot series past strain_min, as the run summary computes them
// (analysis::independent_samples, the mean degree as the reference); NaN without the series.
double snapshots_n_eff(const h5::File& f, const std::string& k_group);

}  // namespace thicken::io
