#include "analysis/clusters.hpp"

#include <algorithm>

namespace thicken::analysis {

namespace {

// Labels every particle with member(i) true, numbering clusters by their lowest index.
template <class Member>
void label_clusters(std::size_t n, Member member, ImageUnionFind& uf, ClusterSet& out) {
  out.label.assign(n, -1);
  out.size.clear();
  out.wrap_axes.clear();
  out.wrap_rank.clear();
  out.n_members = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!member(i)) continue;
    ++out.n_members;
    const std::int32_t r = uf.find(static_cast<std::int32_t>(i));
    if (out.label[r] < 0) {
      // the root may come later than i: its label is set now, its own turn reuses it
      out.label[r] = static_cast<std::int32_t>(out.size.size());
      out.size.push_back(uf.size_of_root(r));
      out.wrap_axes.push_back(uf.axes_of_root(r));
      out.wrap_rank.push_back(static_cast<std::uint8_t>(uf.rank_of_root(r)));
    }
    out.label[i] = out.label[r];
  }
}

}  // namespace

void find_clusters(const ContactGraph& g, std::span<const std::uint8_t> member, ClusterSet& out, ImageUnionFind& uf) {
  const std::size_t n = g.size();
  uf.reset(n);
  // Every contact appears in both rows; take it once, from the lower index.
  for (std::size_t i = 0; i < n; ++i) {
    if (!member[i]) continue;
    for (std::int64_t e = g.offset[i], end = g.offset[i + 1]; e < end; ++e) {
      const std::int32_t j = g.neighbour[e];
      if (static_cast<std::size_t>(j) > i && member[j]) uf.link(static_cast<std::int32_t>(i), j, g.shift[e]);
    }
  }
  label_clusters(
      n, [&](std::size_t i) { return member[i] != 0; }, uf, out);
}

ClusterSet find_clusters(const ContactGraph& g, std::span<const std::uint8_t> member) {
  ClusterSet cs;
  ImageUnionFind uf;
  find_clusters(g, member, cs, uf);
  return cs;
}

void find_nested_clusters(const ContactGraph& g, std::span<const std::int32_t> level, std::span<const int> ks,
                          NestedClustersWorkspace& w, const std::function<void(int, const ClusterSet&)>& visit) {
  const std::size_t n = g.size();
  std::int32_t maxkey = 0;
  for (const std::int32_t l : level) maxkey = std::max(maxkey, l);
  // contacts bucketed by key = min(level_i, level_j), largest key first
  w.key_start.assign(maxkey + 2, 0);
  for (std::size_t i = 0; i < n; ++i)
    for (std::int64_t e = g.offset[i]; e < g.offset[i + 1]; ++e)
      if (static_cast<std::size_t>(g.neighbour[e]) > i)
        ++w.key_start[maxkey - std::min(level[i], level[g.neighbour[e]]) + 1];
  for (std::int32_t b = 0; b <= maxkey; ++b) w.key_start[b + 1] += w.key_start[b];
  w.edges.resize(w.key_start[maxkey + 1]);
  {
    std::vector<std::int32_t>& fill = w.key_start;  // advanced below, restored after
    for (std::size_t i = 0; i < n; ++i)
      for (std::int64_t e = g.offset[i]; e < g.offset[i + 1]; ++e) {
        const std::int32_t j = g.neighbour[e];
        if (static_cast<std::size_t>(j) > i)
          w.edges[fill[maxkey - std::min(level[i], level[j])]++] =
              PairEntry{static_cast<std::int32_t>(i), j, g.shift[e]};
      }
    // fill[b] now holds the end of bucket b = the start of bucket b + 1
    for (std::int32_t b = maxkey; b > 0; --b) fill[b] = fill[b - 1];
    fill[0] = 0;
  }
  w.ks.assign(ks.begin(), ks.end());
  std::sort(w.ks.begin(), w.ks.end(), std::greater<>());
  w.ks.erase(std::unique(w.ks.begin(), w.ks.end()), w.ks.end());
  w.uf.reset(n);
  std::size_t linked = 0;
  for (const int k : w.ks) {
    // edges with key >= k are the buckets maxkey - key <= maxkey - k
    const std::size_t end = k > maxkey ? 0 : w.key_start[maxkey - std::max(k, 0) + 1];
    for (; linked < end; ++linked) {
      const PairEntry& pe = w.edges[linked];
      w.uf.link(pe.i, pe.j, pe.s);
    }
    label_clusters(
        n, [&](std::size_t i) { return level[i] >= k; }, w.uf, w.clusters);
    visit(k, w.clusters);
  }
}

}  // namespace thicken::analysis
