// Cell-list contact search against the O(N^2) reference (architecture.md), and the graph of a
// given contact list.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <tuple>
#include <vector>

#include "analysis/contact_graph.hpp"
#include "fixtures.hpp"

namespace thicken::analysis {
namespace {

using Entry = std::tuple<std::int32_t, std::int32_t, int, int, int>;

std::vector<Entry> entries(const ContactGraph& g) {
  std::vector<Entry> out;
  for (std::size_t i = 0; i < g.size(); ++i)
    for (std::int64_t e = g.offset[i]; e < g.offset[i + 1]; ++e)
      out.emplace_back(std::int32_t(i), g.neighbour[e], g.shift[e].a, g.shift[e].b, g.shift[e].c);
  std::sort(out.begin(), out.end());
  return out;
}

// Dense random configurations, with and without LE offset and polydispersity: identical graphs,
// shifts included. The LE offsets include one that makes z-crossing pairs wrap in x.
TEST(ContactGraph, CellListEqualsAllPairs) {
  int checked = 0;
  for (const double le : {0.0, 1.7, 5.9}) {
    for (const bool poly : {false, true}) {
      const Snapshot s = testing::random_config(3000, 6.3, 7 + checked, poly, le);
      const ContactGraph fast = build_contact_graph(s), ref = build_contact_graph_reference(s);
      ASSERT_EQ(fast.size(), s.size());
      const auto a = entries(fast), b = entries(ref);
      ASSERT_GT(b.size(), 10000u);  // dense: the comparison means something
      EXPECT_EQ(a, b) << "le_offset=" << le << " poly=" << poly;
      ++checked;
    }
  }
}

// Every directed entry has its reverse with the opposite shift, and the shift reproduces the
// contact distance from wrapped positions: r_j + T(s) - r_i is within a_i + a_j.
TEST(ContactGraph, ShiftsAreConsistent) {
  const Snapshot s = testing::random_config(2000, 5.5, 3, true, 2.2);
  const ContactGraph g = build_contact_graph(s);
  std::size_t n_cross = 0;
  for (std::size_t i = 0; i < g.size(); ++i) {
    for (std::int64_t e = g.offset[i]; e < g.offset[i + 1]; ++e) {
      const std::int32_t j = g.neighbour[e];
      const Shift sh = g.shift[e];
      const double dx = g.x[j] + sh.a * g.box.L[0] + sh.c * g.box.offset - g.x[i];
      const double dy = g.y[j] + sh.b * g.box.L[1] - g.y[i];
      const double dz = g.z[j] + sh.c * g.box.L[2] - g.z[i];
      const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
      EXPECT_LT(r, s.radius[i] + s.radius[j] + 1e-12);
      n_cross += sh.c != 0;
      bool found = false;
      for (std::int64_t f = g.offset[j]; f < g.offset[j + 1]; ++f)
        if (g.neighbour[f] == std::int32_t(i)) found = g.shift[f] == -sh;
      EXPECT_TRUE(found);
    }
  }
  EXPECT_GT(n_cross, 100u);  // the LE boundary was exercised
}

// A given contact list is used as is (no distance test), duplicates and both orientations merged.
TEST(ContactGraph, GivenContactsAreUsed) {
  Snapshot s = testing::cubic_lattice(3, 2.0);  // far apart: no geometric contacts
  s.contacts = {{0, 1}, {1, 0}, {0, 1}, {4, 26}};
  const ContactGraph g = build_contact_graph(s);
  EXPECT_EQ(g.n_contacts(), 2u);
  EXPECT_EQ(g.degree(0), 1);
  EXPECT_EQ(g.degree(1), 1);
  EXPECT_EQ(g.degree(4), 1);
  EXPECT_EQ(g.degree(26), 1);
  EXPECT_EQ(g.degree(2), 0);
  s.contacts.push_back({3, 3});
  EXPECT_THROW(build_contact_graph(s), std::invalid_argument);
  s.contacts.back() = {3, 99};
  EXPECT_THROW(build_contact_graph(s), std::invalid_argument);
}

TEST(ContactGraph, UnwrappedPositionsAreWrapped) {
  Snapshot s = testing::random_config(500, 4.0, 11, false, 1.3);
  const ContactGraph ref = build_contact_graph(s);
  // move every particle by a lattice translation T(a, b, c) of lees_edwards.hpp: same graph
  for (std::size_t i = 0; i < s.size(); ++i) {
    const int a = int(i % 3) - 1, b = int(i % 5) - 2, c = int(i % 7) - 3;
    s.x[i] += a * s.L[0] + c * s.le_offset;
    s.y[i] += b * s.L[1];
    s.z[i] += c * s.L[2];
  }
  const ContactGraph moved = build_contact_graph(s);
  std::vector<std::pair<int, int>> p, q;
  for (const auto& [i, j, a, b, c] : entries(ref)) p.emplace_back(i, j);
  for (const auto& [i, j, a, b, c] : entries(moved)) q.emplace_back(i, j);
  EXPECT_EQ(p, q);
}

}  // namespace
}  // namespace thicken::analysis
