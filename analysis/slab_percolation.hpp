#pragma once
// The paper's percolation criterion (model.md §8, "Data analysis methods"): split each axis into
// n = ceil(L / slab_width) slabs of width L / n <= slab_width; a cluster percolates along that axis
// when every slab holds at least one of its particle centres, in wrapped coordinates. The paper uses
// slab_width = 0.45 d (26, 52, 78 slabs for its three boxes). The Lees-Edwards offset enters only
// through the contacts that build the clusters: positions are binned in the primary box.
#include <cstdint>
#include <vector>

#include "analysis/clusters.hpp"
#include "analysis/contact_graph.hpp"

namespace thicken::analysis {

// Slab of every particle along each axis, computed once per snapshot and shared by all k.
struct SlabIndex {
  int n[3] = {0, 0, 0};
  double width[3] = {0, 0, 0};
  std::vector<std::int32_t> slab[3];
};

// n = ceil(L / w) with a relative tolerance of 1e-9, so that a box that is a whole number of
// slab widths (a lattice test) does not get one extra sliver from rounding.
int slab_count(double L, double slab_width);
void build_slab_index(const ContactGraph& g, double slab_width, SlabIndex& out);

struct SlabWorkspace {
  std::vector<std::int32_t> candidate;  // per cluster: row in bits, or -1
  std::vector<std::uint64_t> bits;
};

// axes[c] bit alpha = cluster c percolates along alpha. Only clusters with at least min(n) particles
// can fill every slab, so only those get a bitset: cost O(N + clusters), no per-call allocation.
void slab_percolation(const ClusterSet& cs, const SlabIndex& slabs, std::vector<std::uint8_t>& axes,
                      SlabWorkspace& work);

}  // namespace thicken::analysis
