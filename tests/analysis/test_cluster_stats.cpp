// S, S_max, P and the size histogram (model.md §8 and §10 item 13).
#include <gtest/gtest.h>

#include "analysis/cluster_stats.hpp"

namespace thicken::analysis {
namespace {

TEST(ClusterStats, SizesOneOneTwoThreeInSeven) {
  const std::vector<std::int64_t> sizes = {1, 3, 1, 2};
  const std::vector<std::uint8_t> perc = {0, 0, 0, 0};
  KResult r;
  std::vector<std::int64_t> scratch;
  cluster_statistics(sizes, perc, 7, 7, r, scratch);
  EXPECT_NEAR(r.S, 15.0 / 7.0, 1e-14);
  EXPECT_EQ(r.S_max, 3);
  EXPECT_EQ(r.largest, 3);
  EXPECT_EQ(r.n_clusters, 4);
  EXPECT_FALSE(r.percolating);
  EXPECT_DOUBLE_EQ(r.P, 0.0);
  const std::vector<SizeCount> h = {{1, 2}, {2, 1}, {3, 1}};
  EXPECT_EQ(r.cluster_sizes, h);
}

TEST(ClusterStats, PercolatingClustersAreLeftOutOfS) {
  const std::vector<std::int64_t> sizes = {5, 1, 2, 40, 3};
  const std::vector<std::uint8_t> perc = {0, 0, 0, 1, 0};
  KResult r;
  std::vector<std::int64_t> scratch;
  cluster_statistics(sizes, perc, 100, 51, r, scratch);
  EXPECT_NEAR(r.S, (25.0 + 1 + 4 + 9) / 100.0, 1e-14);
  EXPECT_EQ(r.S_max, 5);
  EXPECT_EQ(r.largest, 40);
  EXPECT_TRUE(r.percolating);
  EXPECT_DOUBLE_EQ(r.P, 0.40);
  EXPECT_DOUBLE_EQ(r.P_k, 40.0 / 51.0);
  EXPECT_EQ(r.percolating_sizes, std::vector<std::int64_t>{40});
  // the scratch buffer is left clean for the next call
  for (const auto c : scratch) EXPECT_EQ(c, 0);
}

}  // namespace
}  // namespace thicken::analysis
