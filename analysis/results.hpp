#pragma once
// Plain result records, per sample and per run, laid out for io/ to write under /analysis/k<K>/
// (conventions.md) and for json.hpp. No behaviour beyond a few accessors.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace thicken::analysis {

enum class Criterion { slab, wrap };  // which percolation test defines "percolating" (model.md §8)

// One bin of the cluster-size histogram: `count` clusters of `size` particles.
struct SizeCount {
  std::int64_t size = 0, count = 0;
  friend bool operator==(const SizeCount&, const SizeCount&) = default;
};

// Statistics of the clusters of one k at one sample.
// A cluster is "percolating" when it percolates along all three axes by the chosen criterion
// (the paper: "a percolating cluster is present in all directions"); P, P_k, S and S_max use that.
struct KResult {
  int k = 0;
  std::int64_t n_kparticles = 0;  // members: degree >= k (or in the k-core)
  std::int64_t n_clusters = 0;
  std::int64_t n_percolating_clusters = 0;
  std::int64_t n_percolating_particles = 0;
  bool percolating = false;                // R_k at this sample
  std::array<bool, 3> percolating_axes{};  // some cluster percolates along x, y, z
  // Both criteria, whichever is chosen above, so that they can be compared on the same run.
  bool percolating_slab = false, percolating_wrap = false;
  std::array<bool, 3> slab_axes{}, wrap_axes{};
  int wrap_rank = 0;                     // largest loop-lattice dimension among clusters (winding.hpp)
  double P = 0.0;                        // n_percolating_particles / N      (the paper's Methods definition)
  double P_k = 0.0;                      // n_percolating_particles / n_kparticles (its Fig. 4 caption); 0 if none
  double S = 0.0;                        // sum_s s^2 n_s over non-percolating clusters, n_s = count / N
  std::int64_t S_max = 0;                // largest non-percolating cluster (0 if none)
  std::int64_t largest = 0;              // largest cluster of all
  std::vector<SizeCount> cluster_sizes;  // histogram of all clusters, ascending size
  std::vector<std::int64_t> percolating_sizes;  // sizes of the percolating clusters
};

struct SampleResult {
  double strain = 0.0, time = 0.0;
  std::int64_t n_particles = 0;
  std::int64_t n_contacts = 0;
  double mean_degree = 0.0;         // 2 E / N
  std::vector<KResult> kneighbour;  // one per requested k, in the order of AnalysisOptions::k
  std::vector<KResult> kcore;       // same k, k-core membership; empty unless enabled
};

// A run average with its standard error and how it was obtained.
struct Estimate {
  double mean = 0.0, error = 0.0;
  std::int64_t n = 0;      // samples used
  std::int64_t block = 0;  // block length in samples (bootstrap)
  // Independent samples behind the mean, n / (2 tau_int): a binomial error of R_k needs it (fss).
  // 0: not known.
  double n_eff = 0.0;
  std::string method;     // e.g. "circular block bootstrap, 1000 resamples, block 12"
  bool converged = true;  // false: its window did not close, too few independent samples, or a drift
};

struct KSummary {
  int k = 0;
  Estimate R, P, P_k, S, S_max, n_kparticles;
  Estimate R_slab, R_wrap;  // R by each criterion

  // Every estimate with its output name, in output order (JSON, HDF5 attributes).
  template <class F>
  void for_each_estimate(F&& f) const {
    f("R", R), f("R_slab", R_slab), f("R_wrap", R_wrap), f("P", P), f("P_k", P_k), f("S", S);
    f("S_max", S_max), f("n_kparticles", n_kparticles);
  }
};

struct RunSummary {
  double strain_min = 0.0;
  std::int64_t n_samples = 0;  // samples with strain > strain_min
  std::string criterion;       // "slab" or "wrap"
  std::vector<KSummary> kneighbour, kcore;
};

}  // namespace thicken::analysis
