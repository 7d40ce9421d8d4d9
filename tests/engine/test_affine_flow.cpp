// Without noise or interactions, particles on the imposed flow stay on it, through periodic x wraps
// and the LE offset, and every stress term is zero (model.md §10 item 11).
#include <gtest/gtest.h>

#include <cmath>

#include "helpers.hpp"

using namespace thicken;
using namespace thicken::testing;

TEST(AffineFlow, StaysAffineWithZeroStress) {
  Scene s = bare_scene();
  s.flow.rate = 5.0;
  s.drag.eta0 = 1.0;
  s.integrator.dt = 1e-3;
  InitialState st = jittered_lattice(6, 0.05, 0.3, 2);
  Simulation sim(s, st);
  StressByTerm stress;
  for (int k = 0; k < 2000; ++k) sim.step(k % 50 == 0, &stress);  // strain 10: x wraps many times
  const auto& p = sim.particles();
  for (std::size_t i = 0; i < p.size(); ++i) {
    ASSERT_NEAR(p.vx[i] - 5.0 * p.z[i], 0.0, 1e-9) << "particle " << p.tag[i];
    ASSERT_NEAR(p.vy[i], 0.0, 1e-12);
    ASSERT_NEAR(p.vz[i], 0.0, 1e-12);
    ASSERT_NEAR(p.wy[i], 2.5, 1e-12);
  }
  for (const auto& t : stress.term)
    for (double c : t) EXPECT_NEAR(c, 0.0, 1e-12);
}
