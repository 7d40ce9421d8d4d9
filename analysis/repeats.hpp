#pragma once
// Runs of one state point that differ only in their noise seed, combined into one figure: the one
// rule for thicken fss, the sweep's combined table (/combined of summary.h5) and `thicken summary`.
//
// Each run gives a value and its standard error. The combination is the error-weighted mean (weights
// 1/error^2), with the larger of its propagated error sqrt(1 / sum w) and the runs' spread
// sd/sqrt(n): runs of an intermittent point that each stayed in one state report small errors about
// different means, and the spread is then the honest error (bench/RESULTS.md, seed coverage).
//
// An error of 0 carries no weight information (a run whose R_k was 0 or 1 at every snapshot, or a
// single sample): a weighted mean would give that run all the weight. When any error is 0 the
// combination is the plain mean, its error the larger of the plain mean's propagated error
// sqrt(sum e^2) / n and the spread (so all errors 0: the spread; equal values: 0).
//
// Runs whose value or error is not a finite number, or whose error is negative, are left out; n
// counts the runs used. No run left: mean and error are NaN, n = 0. One run: its value and error.
#include <span>

#include "analysis/results.hpp"

namespace thicken::analysis {

// mean, error, n (runs used) and method (which of the rules above gave the error).
Estimate combine_repeats(std::span<const double> values, std::span<const double> errors);

}  // namespace thicken::analysis
