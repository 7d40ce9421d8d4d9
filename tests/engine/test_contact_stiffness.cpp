// The contact stiffness follows the shear rate, k = k0 rate and k_t = kt_ratio k (model.md §0, §1.2):
// the constants a scene gives, the force of a contact at a known overlap, the spring of a sliding
// one, and a collision's peak overlap v0 sqrt(mu_m / (k0 rate)).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "engine/errors.hpp"
#include "engine/pair_forces.hpp"
#include "engine/pair_list.hpp"
#include "helpers.hpp"

using namespace thicken;
using namespace thicken::testing;

namespace {
// Contacts only, stiffness from k0 (contact.k left at 0), no solvent.
Scene contact_scene(double rate, double k0) {
  Scene s = bare_scene();
  s.flow.rate = rate;
  s.contact.enabled = true;
  s.contact.k0 = k0;
  s.contact.k = 0.0;
  s.contact.kt_ratio = 0.4;
  s.contact.mu = 1.0;
  return s;
}
}  // namespace

TEST(ContactStiffness, PhysicsFromASceneScalesWithTheRate) {
  for (double rate : {0.5, 3.0, 20.0}) {
    const Physics ph = make_physics(contact_scene(rate, 2e6));
    EXPECT_DOUBLE_EQ(ph.kn, 2e6 * rate);
    EXPECT_DOUBLE_EQ(ph.kt, 0.4 * 2e6 * rate);
  }
  // An absolute contact.k overrides k0 rate.
  Scene s = contact_scene(3.0, 2e6);
  s.contact.k = 123.0;
  EXPECT_DOUBLE_EQ(make_physics(s).kn, 123.0);
  // Without shear k0 rate = 0: the scene must give contact.k.
  try {
    make_physics(contact_scene(0.0, 2e6));
    FAIL() << "no InputError at rate 0 without contact.k";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("contact.k"), std::string::npos) << e.what();
  }
  // The automatic step follows the contact period pi sqrt(mu / k): dt ~ rate^-1/2 (no lubrication cap here).
  Scene a = contact_scene(1.0, 1e7), b = contact_scene(4.0, 1e7);
  a.integrator.dt = b.integrator.dt = 0.0;
  EXPECT_NEAR(make_physics(a).dt / make_physics(b).dt, 2.0, 1e-12);
}

TEST(ContactStiffness, ContactForceAtAKnownOverlapIsK0RateDelta) {
  // Two spheres overlapping by delta along n = (0.6, 0.8, 0) (both at the same height: the shear
  // flow moves them together), in a run at rate 3 with k0 = 2e6: |F| = 6e6 delta, repulsive.
  const double rate = 3.0, k0 = 2e6, delta = 1.5e-3, r = 1 - delta;
  const double xi[3] = {3.0, 3.0, 4.0}, xj[3] = {3.0 + 0.6 * r, 3.0 + 0.8 * r, 4.0};
  Simulation sim(contact_scene(rate, k0), two_particles(8.0, xi, xj));
  const auto& p = sim.particles();
  const std::size_t i = index_of(p, 0), j = index_of(p, 1);
  const double f = k0 * rate * delta;
  EXPECT_NEAR(p.fx[i], -0.6 * f, 1e-9 * f);
  EXPECT_NEAR(p.fy[i], -0.8 * f, 1e-9 * f);
  EXPECT_NEAR(p.fx[j], 0.6 * f, 1e-9 * f);
  EXPECT_NEAR(p.fy[j], 0.8 * f, 1e-9 * f);
}

TEST(ContactStiffness, TangentialSpringIsKtRatioK0Rate) {
  // One pass from a new contact with j sliding at u along z: F_t = k_t u dt on i, k_t = 0.4 k0 rate.
  const double rate = 2.0, k0 = 1e6, delta = 2e-3, u = 0.5, dt = 1e-5;
  Scene s = contact_scene(rate, k0);
  s.integrator.dt = dt;
  const Physics ph = make_physics(s);
  Particles p;
  p.resize(2);
  p.x = {3.0, 4.0 - delta}, p.y = {4.0, 4.0}, p.z = {4.0, 4.0};
  p.vz = {0.0, u};
  p.vx = {rate * 4.0, rate * 4.0};  // on the flow: no relative velocity along x
  Box box;
  box.set_lengths(8.0, 8.0, 8.0);
  box.rate = rate;
  PairList list;
  PairListBuilder().rebuild(p, box, ph.cutoff + ph.skin, 0.0, list);
  PairForces forces(ph, 1);
  forces.compute(p, box, list, 1, dt, false);
  const std::size_t i = index_of(p, 0);
  EXPECT_NEAR(p.fz[i], 0.4 * k0 * rate * u * dt, 1e-9 * k0 * rate * u * dt);
  EXPECT_NEAR(p.fx[i], -k0 * rate * delta, 1e-9 * k0 * rate * delta);
}

TEST(ContactStiffness, CollisionPeakOverlapFollowsK0Rate) {
  // Head-on along y (the vorticity axis, at one height: the flow does not separate them), approach
  // speed v0, no dissipation: peak overlap v0 sqrt(mu_m / k) with mu_m = m/2 and k = k0 rate, so
  // at rate 4 half of that at rate 1.
  const double k0 = 1.25e7, v0 = 1.0;
  for (double rate : {1.0, 4.0}) {
    Scene s = contact_scene(rate, k0);
    s.contact.mu = 0.0;
    const double k = k0 * rate;
    s.integrator.dt = M_PI * std::sqrt(0.5 / k) / 400;
    const double a[3] = {3.0, 3.0, 4.0}, b[3] = {3.0, 4.0, 4.0};
    InitialState st = two_particles(8.0, a, b);
    st.vx = {rate * 4.0, rate * 4.0}, st.vy = {0.5 * v0, -0.5 * v0}, st.vz = {0, 0};
    Simulation sim(s, st);
    double peak = 0;
    for (int k2 = 0; k2 < 1000; ++k2) {
      sim.step(false);
      const auto& p = sim.particles();
      const std::size_t i = index_of(p, 0), j = index_of(p, 1);
      peak = std::max(peak, 1.0 - (p.y[j] - p.y[i]));
    }
    EXPECT_NEAR(peak, v0 * std::sqrt(0.5 / k), 5e-3 * v0 * std::sqrt(0.5 / k)) << "rate " << rate;
  }
}

TEST(ContactStiffness, DashpotIsTheSpringsDampingRatioAndVerletOnly) {
  Scene s = contact_scene(5.0, 1e7);
  s.contact.damping_ratio = 0.5;
  // 2 zeta sqrt(k mu_m), mu_m = m/2: critical damping of the pair's own spring at zeta = 1.
  EXPECT_DOUBLE_EQ(make_physics(s).c_dash, 2 * 0.5 * std::sqrt(5e7 * 0.5));
  s.contact.enabled = false;
  EXPECT_EQ(make_physics(s).c_dash, 0.0);
  // The implicit and overdamped integrators have no dashpot in their resistance matrix: refused.
  s.contact.enabled = true;
  s.drag.eta0 = 1.0;
  for (const char* type : {"implicit", "overdamped"}) {
    s.integrator.type = type;
    try {
      make_physics(s);
      ADD_FAILURE() << type << " accepted a contact dashpot";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("contact.damping_ratio"), std::string::npos) << e.what();
    }
  }
}
