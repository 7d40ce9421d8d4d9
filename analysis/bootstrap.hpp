#pragma once
// Errors of run averages over strain by the circular block bootstrap (Politis & Romano 1992),
// as model.md §8 asks: samples along strain are correlated (R_k switches on and off over a few
// strain units), so resampling single samples would underestimate the error.
//
// Block length (in samples). By default b = 10 tau_int, at least n^(1/3) and at most n/5, where
// tau_int is the integrated autocorrelation time of the series itself (autocorrelation.hpp).
// Why 10 tau_int: the block bootstrap variance of the mean is the Bartlett-weighted sum of the
// autocovariances up to lag b, which for an exponentially correlated series falls short of the
// true variance by about tau_int / b: b = 10 tau_int keeps that bias near 10 % in variance (5 % in
// the error). n^(1/3) is the classic rate for the optimal block when correlation is short; n/5
// keeps at least five blocks (if that cap binds, the method string says so and the error is likely
// low: run longer). A block length can also be imposed (BootstrapOptions::block).
// Resampling is deterministic: a splitmix64 stream from a fixed seed, so reruns give equal errors.
#include <cstdint>
#include <span>
#include <string>

namespace thicken::analysis {

struct BootstrapOptions {
  std::int64_t block = 0;       // samples per block; 0 = automatic (above)
  int resamples = 1000;
  std::uint64_t seed = 20221001;  // fixed: errors are reproducible
};

struct BootstrapResult {
  double mean = 0.0;   // of the original series
  double error = 0.0;  // standard deviation of the resampled means
  std::int64_t block = 0;
  int resamples = 0;
  bool block_capped = false;  // the automatic block hit n/5
  double tau_int = 0.5;       // samples, as estimated
  std::string method() const;
};

std::int64_t automatic_block_length(std::span<const double> x, double* tau_int = nullptr,
                                    bool* capped = nullptr);
BootstrapResult block_bootstrap_mean(std::span<const double> x, const BootstrapOptions& o = {});

}  // namespace thicken::analysis
