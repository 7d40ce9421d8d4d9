#pragma once
// Whether a run knows its percolation figures well enough to stop (run.target_R_error,
// target_P_error, target_S_error at k = run.target_k): what the finite-size scaling needs of a
// point is R_k, P_k and S_k, so a point stops when their errors are reached, not after a fixed
// strain. The figures and errors are the run summary's (analysis/run_summary.hpp: block bootstrap
// over the window, the contact network's correlation as the reference, the drift check).
#include <span>
#include <string>

#include "analysis/results.hpp"
#include "engine/params.hpp"

namespace thicken::run {

struct PercolationCheck {
  bool asked = false;  // some target > 0
  bool met = false;    // every target asked holds and every estimate it uses has converged
  double R = 0, R_error = 0, P = 0, P_error = 0, S = 0, S_error = 0;
  double n_eff = 0;  // independent samples of the contact network over the window
  std::string why;   // what is missing, when not met
};

// A saturated R (0 or 1 at every sample) has no variance and a bootstrap error of 0, yet with
// n_eff independent snapshots it is only known to about 1/n_eff: its error is at least the
// binomial one of a Jeffreys estimate, sqrt(p (1 - p) / n_eff) with p = (R n_eff + 1/2) / (n_eff + 1).
double binomial_floor(double R, double n_eff);

PercolationCheck check_percolation(std::span<const analysis::SampleResult> samples, const RunParams& run, bool by_time);

}  // namespace thicken::run
