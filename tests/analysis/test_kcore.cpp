// Core numbers (Batagelj-Zaversnik peeling) against brute-force pruning for every k.
#include <gtest/gtest.h>

#include <random>

#include "analysis/kcore.hpp"
#include "analysis/membership.hpp"
#include "fixtures.hpp"

namespace thicken::analysis {
namespace {

// Remove members with fewer than k member neighbours until none is left to remove.
std::vector<std::uint8_t> brute_kcore(const ContactGraph& g, int k) {
  std::vector<std::uint8_t> in(g.size(), 1);
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t i = 0; i < g.size(); ++i) {
      if (!in[i]) continue;
      int d = 0;
      for (const auto j : g.row(i)) d += in[j];
      if (d < k) {
        in[i] = 0;
        changed = true;
      }
    }
  }
  return in;
}

TEST(KCore, EqualsBrutePeeling) {
  std::mt19937_64 rng(99);
  int nontrivial = 0;
  for (const double density : {0.6, 0.9, 1.3}) {
    const double L = 7.0;
    const Snapshot s = testing::random_config(std::size_t(density * L * L * L), L, rng(), true, 2.0);
    const ContactGraph g = build_contact_graph(s);
    const std::vector<std::int32_t> core = core_numbers(g);
    int maxcore = 0;
    for (const auto c : core) maxcore = std::max(maxcore, int(c));
    for (int k = 0; k <= maxcore + 1; ++k) {
      std::vector<std::uint8_t> mask;
      kcore_mask(core, k, mask);
      EXPECT_EQ(mask, brute_kcore(g, k)) << "density " << density << " k " << k;
      std::vector<std::uint8_t> kn;
      kneighbour_mask(g, k, kn);
      // the k-core is a subset of the k-neighbour particles, often a strict one
      std::size_t ncore = 0, nkn = 0;
      for (std::size_t i = 0; i < mask.size(); ++i) {
        EXPECT_LE(mask[i], kn[i]);
        ncore += mask[i];
        nkn += kn[i];
      }
      nontrivial += ncore > 0 && ncore < nkn;
    }
  }
  EXPECT_GT(nontrivial, 3);
}

}  // namespace
}  // namespace thicken::analysis
