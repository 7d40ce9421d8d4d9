#pragma once
// Errors of run averages over strain by the circular block bootstrap (Politis & Romano 1992),
// as model.md §8 asks: samples along strain are correlated (R_k switches on and off over a few
// strain units), so resampling single samples would underestimate the error.
//
// Block length (in samples). By default b = 10 tau_int, at least n^(1/3) (and the window of a
// reference series, BootstrapOptions::reference) and at most n/5, with
// tau_int the estimate of autocorrelation.hpp (the one the time-series errors use, mean_error.hpp).
// n^(1/3) is the classic rate for the optimal block when correlation is short; n/5 keeps at least
// five blocks. A block length can also be imposed (BootstrapOptions::block).
//
// Bias correction. The bootstrap variance of the mean is the Bartlett-weighted sum of the
// autocovariances about the sample mean up to lag b: it lacks about tau_int / b of the true
// variance (exact for an exponential tail; an upper bound for AR(1)) and, through the sample mean,
// about b / n. The variance of the resampled means is divided by 1 - b/n - tau_int/b, so that on
// average the bootstrap gives the same error as mean_error.hpp (tests/analysis/
// test_error_coverage.cpp). With a reference, the part of tau_int beyond the series' own window
// lacks tau_ref / b instead. A block so short that this factor is below 1/2 is not corrected, and
// the method string says the error is likely underestimated.
// Drift. A series whose halves differ beyond their errors (drift.hpp, with the reference's window)
// is not converged, and its error is at least that difference.
// Resampling is deterministic: a splitmix64 stream from a fixed seed, so reruns give equal errors.
#include <cstdint>
#include <span>
#include <string>

#include "analysis/autocorrelation.hpp"
#include "analysis/drift.hpp"

namespace thicken::analysis {

inline constexpr double kBlockPerTau = 10.0;  // automatic block length in units of tau_int

struct BootstrapOptions {
  std::int64_t block = 0;  // samples per block; 0 = automatic (above)
  int resamples = 1000;
  std::uint64_t seed = 20221001;  // fixed: errors are reproducible
  // The series derives from a reference series (the cluster figures from the contact network):
  // its autocorrelation window is at least the reference's (autocorrelation.hpp), and it is not
  // converged while the reference is not. Unset (n = 0): the series alone decides.
  AutocorrelationTime reference;
};

struct BootstrapResult {
  double mean = 0.0;   // of the original series
  double error = 0.0;  // standard deviation of the resampled means, bias-corrected, raised by the drift check
  double stationary_error = 0.0;  // the same before the drift check
  double raw_error = 0.0;         // the same without the correction
  double correction = 1.0;        // error / raw_error
  std::int64_t n = 0;
  std::int64_t block = 0;
  int resamples = 0;
  bool block_capped = false;  // the automatic block hit n/5
  bool corrected = false;     // false: the block is too short for tau_int (see above)
  AutocorrelationTime tau;    // of the series
  DriftCheck drift;           // split-half check: a drifting series' error is at least the halves' difference
  std::string note;           // convergence_note(tau), else the reference's: "" or "not converged: .."
  bool converged() const { return note.empty(); }
  std::string method() const;
};

// min_block: the reference's window, so that a block spans the slow correlation that a small
// tau_int of a spiky series hides (10 tau_int would not).
std::int64_t automatic_block_length(const AutocorrelationTime& a, bool* capped = nullptr, std::int64_t min_block = 0);
BootstrapResult block_bootstrap_mean(std::span<const double> x, const BootstrapOptions& o = {});

}  // namespace thicken::analysis
