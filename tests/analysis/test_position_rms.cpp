// analysis::position_rms against hand-made displacements across the Lees-Edwards boundaries and
// against a brute-force search over the image lattice T(a, b, c) = (a Lx + c offset, b Ly, c Lz)
// (analysis/lees_edwards.hpp), which shares no code with the engine's minimum image.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "analysis/position_rms.hpp"

namespace thicken::analysis {
namespace {

// Box 6 x 5 x 4 at strain 0.8: offset 0.8 Lz = 3.2.
Snapshot empty_frame() {
  Snapshot s;
  s.L[0] = 6, s.L[1] = 5, s.L[2] = 4;
  s.strain = 0.8;
  s.le_offset = 3.2;
  return s;
}

void add(Snapshot& s, double x, double y, double z) { s.x.push_back(x), s.y.push_back(y), s.z.push_back(z); }

TEST(PositionRms, DisplacementsAcrossTheBoundariesCountTheShortWay) {
  Snapshot a = empty_frame(), b = empty_frame();
  // Each particle moves by a known displacement d and is wrapped back into the box by hand: a z
  // crossing moves x by -+ offset (the image above is offset by +3.2), then x and y are periodic.
  add(a, 1.0, 1.0, 3.9), add(b, 1.1 - 3.2 + 6.0, 1.0, 0.2);  // d = (0.1, 0, 0.3), up through z = Lz
  add(a, 5.0, 2.0, 0.1), add(b, 4.8 + 3.2 - 6.0, 2.0, 3.8);  // d = (-0.2, 0, -0.3), down through z = 0
  add(a, 5.9, 4.9, 2.0), add(b, 0.3, 0.1, 2.0);              // d = (0.4, 0.2, 0), through x = Lx and y = Ly
  add(a, 3.0, 2.5, 2.0), add(b, 3.0, 2.5, 2.0);              // d = 0
  const double sum = (0.01 + 0.09) + (0.04 + 0.09) + (0.16 + 0.04) + 0.0;
  EXPECT_NEAR(position_rms(a, b), std::sqrt(sum / 4), 1e-12);
  EXPECT_NEAR(position_rms(b, a), std::sqrt(sum / 4), 1e-12);
  // Without the offset the first two would be about 3 d apart: the test would see it.
  Snapshot no_offset = b;
  no_offset.le_offset = 0;
  a.le_offset = 0;
  EXPECT_GT(position_rms(a, no_offset), 1.0);
}

TEST(PositionRms, EqualsTheShortestImageOverTheLattice) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0, 1), d(-0.6, 0.6);
  for (const double offset : {0.0, 1.7, 5.9}) {
    Snapshot a = empty_frame(), b = empty_frame();
    a.le_offset = b.le_offset = offset;
    double sum = 0;
    for (int i = 0; i < 500; ++i) {
      add(a, u(rng) * a.L[0], u(rng) * a.L[1], u(rng) * a.L[2]);
      // b anywhere within 0.6 per axis of a, wrapped by hand as above
      double x = a.x.back() + d(rng), y = a.y.back() + d(rng), z = a.z.back() + d(rng);
      if (z >= a.L[2]) z -= a.L[2], x -= offset;
      if (z < 0) z += a.L[2], x += offset;
      add(b, x - a.L[0] * std::floor(x / a.L[0]), y - a.L[1] * std::floor(y / a.L[1]), z);
      double best = INFINITY;
      for (int ia = -2; ia <= 2; ++ia)
        for (int ib = -1; ib <= 1; ++ib)
          for (int ic = -1; ic <= 1; ++ic) {
            const double dx = b.x[i] + ia * a.L[0] + ic * offset - a.x[i], dy = b.y[i] + ib * a.L[1] - a.y[i],
                         dz = b.z[i] + ic * a.L[2] - a.z[i];
            best = std::min(best, dx * dx + dy * dy + dz * dz);
          }
      sum += best;
    }
    EXPECT_NEAR(position_rms(a, b), std::sqrt(sum / 500), 1e-12) << "offset " << offset;
  }
}

TEST(PositionRms, RefusesFramesOfAnotherSystemOrTime) {
  Snapshot a = empty_frame(), b = empty_frame();
  add(a, 1, 1, 1), add(b, 1, 1, 1);
  EXPECT_EQ(position_rms(a, b), 0.0);
  Snapshot later = b;
  later.strain = 0.81;
  EXPECT_THROW(position_rms(a, later), std::invalid_argument);
  Snapshot bigger = b;
  bigger.L[1] = 5.5;
  EXPECT_THROW(position_rms(a, bigger), std::invalid_argument);
  add(b, 2, 2, 2);
  EXPECT_THROW(position_rms(a, b), std::invalid_argument);
}

}  // namespace
}  // namespace thicken::analysis
