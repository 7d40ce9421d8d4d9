// Union-find clusters and wrapping flags against an independent breadth-first search that carries
// unwrapped image offsets (model.md §8: "BFS with unwrapped displacements"), on random graphs.
#include <gtest/gtest.h>

#include <map>
#include <queue>
#include <random>

#include "analysis/clusters.hpp"
#include "analysis/membership.hpp"
#include "analysis/winding.hpp"
#include "fixtures.hpp"

namespace thicken::analysis {
namespace {

struct BfsClusters {
  std::vector<int> comp;  // per particle, -1 for non-members
  std::vector<std::int64_t> size;
  std::vector<std::uint8_t> axes;
  std::vector<int> rank;
};

BfsClusters bfs(const ContactGraph& g, const std::vector<std::uint8_t>& member) {
  const std::size_t n = g.size();
  BfsClusters out;
  out.comp.assign(n, -1);
  std::vector<Image> off(n);
  for (std::size_t s = 0; s < n; ++s) {
    if (!member[s] || out.comp[s] >= 0) continue;
    const int c = static_cast<int>(out.size.size());
    Winding w;
    std::int64_t count = 0;
    std::queue<std::size_t> q;
    q.push(s);
    out.comp[s] = c;
    off[s] = {0, 0, 0};
    while (!q.empty()) {
      const std::size_t i = q.front();
      q.pop();
      ++count;
      for (std::int64_t e = g.offset[i]; e < g.offset[i + 1]; ++e) {
        const std::size_t j = g.neighbour[e];
        if (!member[j]) continue;
        const Image oj = {off[i][0] + g.shift[e].a, off[i][1] + g.shift[e].b, off[i][2] + g.shift[e].c};
        if (out.comp[j] < 0) {
          out.comp[j] = c;
          off[j] = oj;
          q.push(j);
        } else {
          w.add({oj[0] - off[j][0], oj[1] - off[j][1], oj[2] - off[j][2]});
        }
      }
    }
    out.size.push_back(count);
    out.axes.push_back(w.axes());
    out.rank.push_back(w.rank());
  }
  return out;
}

TEST(Clusters, UnionFindEqualsBfsOnRandomGraphs) {
  std::mt19937_64 rng(2024);
  int n_wrapping = 0, n_graphs = 0;
  for (const double L : {5.0, 6.5, 8.0}) {
    for (const double le : {0.0, 1.3, 3.7}) {
      // densities around the geometric percolation threshold, so clusters of all kinds appear
      const Snapshot s = testing::random_config(std::size_t(0.75 * L * L * L), L, rng(), true, le);
      const ContactGraph g = build_contact_graph(s);
      for (const int k : {0, 1, 2, 3, 4}) {
        std::vector<std::uint8_t> mask;
        kneighbour_mask(g, k, mask);
        // knock out a random 10 % too, so that masks are not just degree thresholds
        for (auto& m : mask)
          if (rng() % 10 == 0) m = 0;
        const ClusterSet uf = find_clusters(g, mask);
        const BfsClusters ref = bfs(g, mask);
        ASSERT_EQ(uf.n_clusters(), ref.size.size());
        // same partition: the map between labels is a bijection
        std::map<int, int> to_ref;
        for (std::size_t i = 0; i < g.size(); ++i) {
          ASSERT_EQ(uf.label[i] < 0, ref.comp[i] < 0);
          if (uf.label[i] < 0) continue;
          auto [it, fresh] = to_ref.emplace(uf.label[i], ref.comp[i]);
          ASSERT_EQ(it->second, ref.comp[i]);
        }
        ASSERT_EQ(to_ref.size(), ref.size.size());
        for (const auto& [c, rc] : to_ref) {
          EXPECT_EQ(uf.size[c], ref.size[rc]);
          EXPECT_EQ(uf.wrap_axes[c], ref.axes[rc]);
          EXPECT_EQ(uf.wrap_rank[c], ref.rank[rc]);
          n_wrapping += uf.wrap_rank[c] > 0;
        }
        ++n_graphs;
      }
    }
  }
  EXPECT_EQ(n_graphs, 45);
  EXPECT_GT(n_wrapping, 10);  // the winding comparison was exercised
}

}  // namespace
}  // namespace thicken::analysis

namespace thicken::analysis {
namespace {

// The one-pass nested union-find over several k gives the same clusters as one pass per k, for
// degree levels and core-number levels.
TEST(Clusters, NestedEqualsOnePassPerK) {
  const Snapshot s = testing::random_config(2500, 8.0, 5, true, 2.9);
  const ContactGraph g = build_contact_graph(s);
  std::vector<std::int32_t> degree(g.size());
  for (std::size_t i = 0; i < g.size(); ++i) degree[i] = g.degree(i);
  const std::vector<int> ks = {3, 0, 6, 2, 4, 5, 1, 40, 3};
  NestedClustersWorkspace w;
  int visited = 0;
  find_nested_clusters(g, degree, ks, w, [&](int k, const ClusterSet& cs) {
    std::vector<std::uint8_t> mask;
    kneighbour_mask(g, k, mask);
    const ClusterSet ref = find_clusters(g, mask);
    EXPECT_EQ(cs.label, ref.label) << k;
    EXPECT_EQ(cs.size, ref.size) << k;
    EXPECT_EQ(cs.wrap_axes, ref.wrap_axes) << k;
    EXPECT_EQ(cs.wrap_rank, ref.wrap_rank) << k;
    EXPECT_EQ(cs.n_members, ref.n_members) << k;
    ++visited;
  });
  EXPECT_EQ(visited, 8);  // distinct k only
}

}  // namespace
}  // namespace thicken::analysis
