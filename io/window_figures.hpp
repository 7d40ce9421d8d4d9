#pragma once
// A run's time-series figures over a strain window, from /timeseries by the estimator of /summary
// (analysis/window_mean.hpp): `thicken summary --strain-min --strain-max`. Over the window of
// /summary (strain_min to the end) they are /summary's own.
#include "analysis/window_mean.hpp"
#include "io/h5.hpp"
#include "io/sweep_summary.hpp"

namespace thicken::io {

// eta_r with its error, n_eff and convergence, and mean_contacts with its error where /timeseries
// has it (an analyze output with the peer's log has eta_r only). InputError naming the file when it
// has no /timeseries/eta_r, averages over time (a run without shear), or the window keeps no sample.
Figures read_window_figures(const h5::File& f, const analysis::StrainWindow& w);

}  // namespace thicken::io
