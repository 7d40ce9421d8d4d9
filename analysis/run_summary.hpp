#pragma once
// Per-run figures from the per-sample results (model.md §8): R = the fraction of samples with
// strain > strain_min at which a cluster percolates in all directions, and the means of P, P_k,
// S, S_max and N_k, each with a block-bootstrap error over strain (bootstrap.hpp) and its
// independent samples n_eff (R_k's binomial error needs them; a series without variance takes the
// contact network's). With no sample past strain_min the k lists are empty and n_samples is 0.
#include <span>

#include "analysis/bootstrap.hpp"
#include "analysis/results.hpp"

namespace thicken::analysis {

struct SummaryOptions {
  double strain_min = 10.0;  // the paper averages over gamma > 10 (scene: run.strain_min)
  bool by_time = false;      // strain_min and block_strain are times (runs without shear)
  // Block length in strain units; 0 = automatic per quantity (bootstrap.hpp). Converted to samples
  // with the median strain (or time) step of the samples used.
  double block_strain = 0.0;
  int resamples = 1000;
  std::uint64_t seed = 20221001;
  Criterion criterion = Criterion::slab;  // recorded in the summary (which test defined R)
};

// Samples may come in any order; they are taken in order of strain.
RunSummary summarize(std::span<const SampleResult> samples, const SummaryOptions& o = {});

// The independent samples of a cluster figure's series: n / (2 tau_int) of its own autocorrelation
// (summed at least over the contact network's window, `reference` being the mean degree's); a series
// without variance has no tau_int of its own, and its samples are as independent as the network's.
double independent_samples(const AutocorrelationTime& own, const AutocorrelationTime& reference);

}  // namespace thicken::analysis
