#pragma once
// Clusters of the member particles (model.md §8): connected components of the subgraph induced on
// the members, i.e. joined through contacts between two members, found by union-find. Each cluster
// also gets its wrapping flags from the loops it closes (winding.hpp).
#include <cstdint>
#include <span>
#include <vector>

#include "analysis/contact_graph.hpp"
#include "analysis/image_union_find.hpp"

namespace thicken::analysis {

struct ClusterSet {
  std::vector<std::int32_t> label;     // per particle: cluster id, or -1 for non-members
  std::vector<std::int64_t> size;      // per cluster
  std::vector<std::uint8_t> wrap_axes;  // per cluster: bit alpha = wraps along axis alpha
  std::vector<std::uint8_t> wrap_rank;  // per cluster: dimension of its loop lattice (0..3)
  std::int64_t n_members = 0;
  std::size_t n_clusters() const { return size.size(); }
};

// Cluster ids are numbered in order of each cluster's lowest particle index (deterministic).
void find_clusters(const ContactGraph& g, std::span<const std::uint8_t> member, ClusterSet& out,
                   ImageUnionFind& uf);
ClusterSet find_clusters(const ContactGraph& g, std::span<const std::uint8_t> member);

}  // namespace thicken::analysis
