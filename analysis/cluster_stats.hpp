#pragma once
// Per-sample cluster statistics (model.md §8): P, P_k, S, S_max, the largest cluster and the size
// histogram, from cluster sizes and which clusters percolate.
#include <cstdint>
#include <span>
#include <vector>

#include "analysis/results.hpp"

namespace thicken::analysis {

// Fills the statistics fields of r (not k, not the per-axis flags). N is the total particle count,
// n_members the number of k-particles. S = sum over non-percolating clusters of s^2 / N, i.e.
// sum_s s^2 n_s with n_s = (number of such clusters of size s) / N, with no division by sum s n_s.
// scratch is a reusable buffer for the histogram.
void cluster_statistics(std::span<const std::int64_t> sizes, std::span<const std::uint8_t> percolating, std::int64_t N,
                        std::int64_t n_members, KResult& r, std::vector<std::int64_t>& scratch);

}  // namespace thicken::analysis
