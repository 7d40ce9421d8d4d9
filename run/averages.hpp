#pragma once
// The run's averages over its window (analysis/mean_error.hpp), with the reason in words where
// there is no number: what /summary records and `thicken run` prints.
#include <string>
#include <vector>

#include "analysis/mean_error.hpp"
#include "engine/physics.hpp"
#include "run/series.hpp"

namespace thicken::run {

inline constexpr const char* kEtaRUndefined = "undefined at rate 0: eta_r = sigma_xz / (eta0 rate)";
inline constexpr const char* kEtaRWithoutSolvent =
    "undefined without a solvent (drag.eta0 = 0): eta_r = sigma_xz / (eta0 rate)";

// The mean of v (one value per sample of ser) over the window; without a sample in it, n = 0 and
// the method says why. eta_r has none at rate 0 or without a solvent.
analysis::MeanEstimate estimate(const Series& ser, const std::vector<double>& v, bool is_eta_r = false);

// 1 + 2.5 phi, or 1 when validation.one_body_stresslet has put 2.5 phi into eta_r already: what a
// rheometer's relative viscosity adds to eta_r.
double eta_r_total_offset(const Physics& ph, double phi);

}  // namespace thicken::run
