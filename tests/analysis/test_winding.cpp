// The wrapping flags and rank read from loop image counts (winding.hpp), by hand.
#include <gtest/gtest.h>

#include "analysis/winding.hpp"

namespace thicken::analysis {
namespace {

Winding of(std::initializer_list<Image> v) {
  Winding w;
  for (const Image& i : v) w.add(i);
  return w;
}

TEST(Winding, FlagsAndRank) {
  EXPECT_EQ(of({}).axes(), 0);
  EXPECT_EQ(of({{0, 0, 0}}).rank(), 0);
  EXPECT_EQ(of({{1, 0, 0}}).axes(), 0b001);
  EXPECT_EQ(of({{0, -2, 0}}).axes(), 0b010);
  EXPECT_EQ(of({{0, 0, 1}}).axes(), 0b100);
  // A loop through the sheared boundary has no x winding of its own (offset defined mod Lx)...
  EXPECT_EQ(of({{1, 0, 1}}).axes(), 0b100);
  EXPECT_EQ(of({{-1, 0, 1}}).axes(), 0b100);
  // ...but two of them with different x counts combine into a pure x loop.
  const Winding two = of({{1, 0, 1}, {0, 0, 1}});
  EXPECT_EQ(two.rank(), 2);
  EXPECT_EQ(two.axes(), 0b101);
  EXPECT_EQ(of({{2, 0, 2}, {1, 0, 1}}).rank(), 1);  // parallel: still a chain
  EXPECT_EQ(of({{1, 1, 0}}).axes(), 0b011);         // diagonal in the xy plane wraps both
  EXPECT_EQ(of({{0, 1, 1}, {0, 2, 2}}).axes(), 0b110);
  const Winding three = of({{1, 0, 1}, {0, 1, 1}, {1, 1, 1}});
  EXPECT_EQ(three.rank(), 3);
  EXPECT_EQ(three.axes(), 0b111);
  EXPECT_EQ(of({{1, 0, 0}, {0, 1, 0}, {1, 1, 0}}).rank(), 2);  // coplanar
  Winding m = of({{1, 0, 1}});
  m.merge(of({{0, 0, 1}, {0, 1, 0}}));
  EXPECT_EQ(m.rank(), 3);
  EXPECT_EQ(m.axes(), 0b111);
}

}  // namespace
}  // namespace thicken::analysis
