// Coulomb slip of the tangential spring and the torques it gives (model.md §1.3, §10 item 8).
#include <gtest/gtest.h>

#include <cmath>

#include "engine/pair_forces.hpp"
#include "engine/pair_list.hpp"
#include "helpers.hpp"

using namespace thicken;
using namespace thicken::testing;

namespace {
// Two frictional spheres (k = k_t = 1e4, mu = 1) along x at overlap `delta`, j sliding along +y at
// speed u; the pair list built, the particles in its order.
struct SlidingPair {
  Physics ph;
  Particles p;
  Box box;
  PairList list;

  SlidingPair(double delta, double u) {
    Scene s = bare_scene();
    s.contact.enabled = true;
    s.contact.k = 1e4;
    s.contact.mu = 1.0;
    s.integrator.dt = 1e-4;
    ph = make_physics(s);
    p.resize(2);
    p.x = {3.0, 4.0 - delta}, p.y = {4.0, 4.0}, p.z = {4.0, 4.0};
    p.vy = {0.0, u};
    box.set_lengths(8.0, 8.0, 8.0);
    PairListBuilder().rebuild(p, box, ph.cutoff + ph.skin, 0.0, list);
  }
};
}  // namespace

TEST(Friction, SpringGrowsThenSaturatesAtCoulombCap) {
  // Two spheres held at overlap delta along x; j slides along +y at speed u relative to i.
  const double delta = 1e-3, u = 0.5, k = 1e4;
  SlidingPair sp(delta, u);
  auto& [ph, p, box, list] = sp;
  PairForces forces(ph, 1);
  const std::size_t i = index_of(p, 0), j = index_of(p, 1);
  const double fn = k * delta, cap = 1.0 * fn;
  const int steps_to_cap = static_cast<int>(cap / (k * u * 1e-4));  // k_t u t = mu F_N
  for (int step = 1; step <= 2 * steps_to_cap; ++step) {
    forces.compute(p, box, list, step, 1e-4, false);
    const double ft = p.fy[i];
    const double expect = std::min(k * u * 1e-4 * step, cap);
    ASSERT_NEAR(ft, expect, 1e-9 * cap) << "step " << step;
    // Torque a n x F_t on each sphere, the same direction for both: n = +x, F_t = +y -> +z.
    ASSERT_NEAR(p.tz[i], 0.5 * ft, 1e-9 * cap);
    ASSERT_NEAR(p.tz[j], 0.5 * ft, 1e-9 * cap);
    ASSERT_NEAR(p.fy[j], -ft, 1e-9 * cap);
  }
  // The stored stretch saturates at mu F_N / k_t = delta.
  ASSERT_EQ(list.pairs(), 1u);
  EXPECT_NEAR(std::hypot(list.hx[0], list.hy[0], list.hz[0]), delta, 1e-12);
  EXPECT_NEAR(p.tz[i], 0.5 * cap, 1e-9);
}

TEST(Friction, SpringIsDeletedWhenTheContactOpens) {
  SlidingPair sp(1e-3, 1.0);
  auto& [ph, p, box, list] = sp;
  PairForces forces(ph, 1);
  forces.compute(p, box, list, 1, 1e-4, false);
  EXPECT_GT(std::abs(list.hy[0]), 0.0);
  p.x[index_of(p, 1)] = 4.01;  // open the contact
  forces.compute(p, box, list, 2, 1e-4, false);
  EXPECT_EQ(list.hy[0], 0.0);
  EXPECT_EQ(p.fy[0], 0.0);
}
