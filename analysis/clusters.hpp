#pragma once
// Clusters of the member particles (model.md §8): connected components of the subgraph induced on
// the members, i.e. joined through contacts between two members, found by union-find. Each cluster
// also gets its wrapping flags from the loops it closes (winding.hpp).
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "analysis/contact_graph.hpp"
#include "analysis/image_union_find.hpp"

namespace thicken::analysis {

struct ClusterSet {
  std::vector<std::int32_t> label;      // per particle: cluster id, or -1 for non-members
  std::vector<std::int64_t> size;       // per cluster
  std::vector<std::uint8_t> wrap_axes;  // per cluster: bit alpha = wraps along axis alpha
  std::vector<std::uint8_t> wrap_rank;  // per cluster: dimension of its loop lattice (0..3)
  std::int64_t n_members = 0;
  std::size_t n_clusters() const { return size.size(); }
};

// Cluster ids are numbered in order of each cluster's lowest particle index (deterministic).
// The simple form: one union-find pass over the contacts between members.
void find_clusters(const ContactGraph& g, std::span<const std::uint8_t> member, ClusterSet& out, ImageUnionFind& uf);
ClusterSet find_clusters(const ContactGraph& g, std::span<const std::uint8_t> member);

// Several k at once when membership is nested in k: member(k) = {i : level[i] >= k} (level = the
// degree for k-neighbour particles, the core number for k-cores, membership.hpp). The contacts
// between members of k are those with min(level_i, level_j) >= k, so with contacts sorted by that
// key the union-find grows from the largest k down and every contact is linked once in total,
// instead of once per k. visit(k, clusters) is called for each distinct k, largest first; the
// ClusterSet equals find_clusters() with the mask of that k.
struct NestedClustersWorkspace {
  ImageUnionFind uf;
  ClusterSet clusters;
  std::vector<std::int32_t> key_start;
  std::vector<PairEntry> edges;
  std::vector<int> ks;
};
void find_nested_clusters(const ContactGraph& g, std::span<const std::int32_t> level, std::span<const int> ks,
                          NestedClustersWorkspace& work, const std::function<void(int, const ClusterSet&)>& visit);

}  // namespace thicken::analysis
