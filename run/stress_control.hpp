#pragma once
// Stress-controlled shear (flow.stress, docs/numerics.md "Stress-controlled shear"): after each
// sample the rate relaxes towards the one that carries the imposed stress,
//   d ln(rate) / dt = (sigma_target - sigma_xz) / (sigma_target tau),
// one explicit step per sample with the sample's mean sigma_xz. Multiplicative, so the rate stays
// positive and the gain follows the flow curve's logarithmic slope; integrated over a run,
// <sigma_xz> = sigma_target - tau sigma_target ln(rate_end / rate_start) / T exactly.
#include <algorithm>
#include <cmath>

namespace thicken::run {

// The largest change of ln(rate) per sample: a start far from the flow curve (or a sample far off
// the target) moves the rate by at most a factor e^0.5, never past zero or to infinity.
inline constexpr double kMaxLogRateStep = 0.5;

// The rate after a sample of length `interval` (time) whose mean shear stress was sigma.
inline double next_rate(double rate, double sigma, double target, double interval, double tau) {
  const double step = interval / tau * (target - sigma) / target;
  return rate * std::exp(std::clamp(step, -kMaxLogRateStep, kMaxLogRateStep));
}

}  // namespace thicken::run
