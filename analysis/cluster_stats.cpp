#include "analysis/cluster_stats.hpp"

#include <algorithm>

namespace thicken::analysis {

void cluster_statistics(std::span<const std::int64_t> sizes, std::span<const std::uint8_t> perc, std::int64_t N,
                        std::int64_t n_members, KResult& r, std::vector<std::int64_t>& count) {
  r.n_kparticles = n_members;
  r.n_clusters = static_cast<std::int64_t>(sizes.size());
  r.n_percolating_clusters = 0;
  r.n_percolating_particles = 0;
  r.S_max = 0;
  r.largest = 0;
  r.percolating_sizes.clear();
  // s^2 summed in integers: exact, and independent of the cluster order
  std::int64_t s2 = 0;
  for (std::size_t c = 0; c < sizes.size(); ++c) {
    const std::int64_t s = sizes[c];
    r.largest = std::max(r.largest, s);
    if (perc[c]) {
      ++r.n_percolating_clusters;
      r.n_percolating_particles += s;
      r.percolating_sizes.push_back(s);
    } else {
      s2 += s * s;
      r.S_max = std::max(r.S_max, s);
    }
  }
  std::sort(r.percolating_sizes.begin(), r.percolating_sizes.end());
  r.percolating = r.n_percolating_clusters > 0;
  r.P = N > 0 ? double(r.n_percolating_particles) / double(N) : 0.0;
  r.P_k = n_members > 0 ? double(r.n_percolating_particles) / double(n_members) : 0.0;
  r.S = N > 0 ? double(s2) / double(N) : 0.0;
  // histogram: dense counts over 1..largest, touched entries only, then compressed
  count.resize(std::max<std::size_t>(count.size(), r.largest + 1), 0);
  for (const std::int64_t s : sizes) ++count[s];
  r.cluster_sizes.clear();
  for (const std::int64_t s : sizes) {
    if (count[s] > 0) {
      r.cluster_sizes.push_back({s, count[s]});
      count[s] = 0;
    }
  }
  std::sort(r.cluster_sizes.begin(), r.cluster_sizes.end(),
            [](const SizeCount& a, const SizeCount& b) { return a.size < b.size; });
}

}  // namespace thicken::analysis
