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

// Stress control (flow.stress): the mean rate over the window with its error, and the viscosity
// the imposed stress and that rate give, eta_r = sigma_target / (eta0 <rate>), its error the rate's
// relative one (the target is exact). n = 0 in rate when there is nothing to average.
struct ControlledFlow {
  analysis::MeanEstimate rate;
  double eta_r = 0, eta_r_error = 0;
};
ControlledFlow controlled_flow(const Series& ser, const Physics& ph);

// 1 + 2.5 phi, or 1 when validation.one_body_stresslet has put 2.5 phi into eta_r already: what a
// rheometer's relative viscosity adds to eta_r.
double eta_r_total_offset(const Physics& ph, double phi);

}  // namespace thicken::run
