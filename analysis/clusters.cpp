#include "analysis/clusters.hpp"

namespace thicken::analysis {

void find_clusters(const ContactGraph& g, std::span<const std::uint8_t> member, ClusterSet& out,
                   ImageUnionFind& uf) {
  const std::size_t n = g.size();
  uf.reset(n);
  // Every contact appears in both rows; take it once, from the lower index.
  for (std::size_t i = 0; i < n; ++i) {
    if (!member[i]) continue;
    for (std::int64_t e = g.offset[i], end = g.offset[i + 1]; e < end; ++e) {
      const std::int32_t j = g.neighbour[e];
      if (static_cast<std::size_t>(j) > i && member[j])
        uf.link(static_cast<std::int32_t>(i), j, g.shift[e]);
    }
  }
  out.label.assign(n, -1);
  out.size.clear();
  out.wrap_axes.clear();
  out.wrap_rank.clear();
  out.n_members = 0;
  // First pass labels roots in order of their cluster's lowest index, second labels the rest.
  for (std::size_t i = 0; i < n; ++i) {
    if (!member[i]) continue;
    ++out.n_members;
    const std::int32_t r = uf.find(static_cast<std::int32_t>(i));
    if (out.label[r] < 0) {
      out.label[r] = static_cast<std::int32_t>(out.size.size());
      out.size.push_back(uf.size_of_root(r));
      out.wrap_axes.push_back(uf.axes_of_root(r));
      out.wrap_rank.push_back(static_cast<std::uint8_t>(uf.rank_of_root(r)));
    }
    out.label[i] = out.label[r];
  }
}

ClusterSet find_clusters(const ContactGraph& g, std::span<const std::uint8_t> member) {
  ClusterSet cs;
  ImageUnionFind uf;
  find_clusters(g, member, cs, uf);
  return cs;
}

}  // namespace thicken::analysis
