// The friction and contact stress of one sliding pair at known positions (model.md §1.2, §1.3, §3):
// sigma = -(1/V) sym(r_ij (x) F_ij), r_ij = x_i - x_j, F_ij the force on i, with the tangential
// force at the Coulomb cap once the spring has slipped, and below it while it sticks.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/pair_forces.hpp"
#include "engine/pair_list.hpp"
#include "helpers.hpp"

using namespace thicken;
using namespace thicken::testing;

namespace {

constexpr double kK = 1e4, kKtRatio = 0.5, kMu = 0.8, kDelta = 2e-3, kU = 0.3, kDt = 1e-4, kL = 8.0;

// Spheres i and j = i + r n overlapping by delta, j sliding at speed u along t relative to i
// (t perpendicular to n), positions held: the pass alone, step after step.
struct SlidingPair {
  Physics ph;
  Particles p;
  Box box;
  PairList list;
  SlidingPair(const double n[3], const double t[3], bool across) {
    Scene s = bare_scene();
    s.contact.enabled = true;
    s.contact.k = kK;
    s.contact.kt_ratio = kKtRatio;
    s.contact.mu = kMu;
    s.integrator.dt = kDt;
    ph = make_physics(s);
    const double r = 1 - kDelta;
    // across: i just below the top, j's copy wrapped to the bottom and shifted by the LE offset
    // (strain 0.37, no shear: the offset alone changes the image)
    const double zi = across ? kL - 0.2 : 4.0;
    double xj = 3.0 + r * n[0], zj = zi + r * n[2];
    box.set_lengths(kL, kL, kL);
    if (across) {
      box.set_strain(0.37);
      zj -= kL, xj -= box.offset;
      xj -= kL * std::floor(xj / kL);
    }
    p.resize(2);
    p.x = {3.0, xj}, p.y = {4.0, 4.0 + r * n[1]}, p.z = {zi, zj};
    p.vx = {0.0, kU * t[0]}, p.vy = {0.0, kU * t[1]}, p.vz = {0.0, kU * t[2]};
    PairListBuilder().rebuild(p, box, ph.cutoff + ph.skin, 0.0, list);
  }
};

// -(1/V) sym(r_ij (x) F) for r_ij = -r n.
Stress virial_of(const double n[3], const double F[3]) {
  const double r = 1 - kDelta, V = kL * kL * kL;
  const double rij[3] = {-r * n[0], -r * n[1], -r * n[2]};
  Stress s{};
  s[XX] = -rij[0] * F[0] / V;
  s[YY] = -rij[1] * F[1] / V;
  s[ZZ] = -rij[2] * F[2] / V;
  s[XY] = -0.5 * (rij[0] * F[1] + rij[1] * F[0]) / V;
  s[XZ] = -0.5 * (rij[0] * F[2] + rij[2] * F[0]) / V;
  s[YZ] = -0.5 * (rij[1] * F[2] + rij[2] * F[1]) / V;
  return s;
}

}  // namespace

TEST(FrictionStress, SlidingPairAtTheCoulombCapAndBelowIt) {
  // n = (0.6, 0, 0.8), sliding along t = (0.8, 0, -0.6) in the x-z plane: F_t on i points along +t
  // (the spring pulls i along with j), |F_t| = k_t u m dt after m steps while it sticks and mu k
  // delta once it slides. With k_t = k/2, mu = 0.8: the cap is reached after mu k delta / (k_t u dt)
  // = 106.7 steps. sigma_xz = (r/V) |F_t| (nz^2 - nx^2)/2 = +0.14 (r/V) |F_t| here.
  const double n[3] = {0.6, 0.0, 0.8}, t[3] = {0.8, 0.0, -0.6};
  const double kt = kKtRatio * kK, cap = kMu * kK * kDelta;
  for (bool across : {false, true}) {
    SlidingPair sp(n, t, across);
    PairForces forces(sp.ph, 1);
    const double V = kL * kL * kL, r = 1 - kDelta;
    for (int step = 1; step <= 200; ++step) {
      const PairForceResult res = forces.compute(sp.p, sp.box, sp.list, step, kDt, true);
      const double ft = std::min(kt * kU * kDt * step, cap);
      const double F[3] = {ft * t[0], ft * t[1], ft * t[2]};
      const Stress e = virial_of(n, F);
      for (int c = 0; c < 6; ++c)
        ASSERT_NEAR(res.virial.term[FRICTION][c] / V, e[c], 1e-9 * cap / V)
            << "step " << step << ", component " << c << ", across " << across;
      if (step == 50 || step == 200) {  // sticking (|F_t| = 0.47 of the cap), then sliding
        EXPECT_NEAR(res.virial.term[FRICTION][XZ] / V, 0.14 * r * ft / V, 1e-12 * cap);
        EXPECT_GT(res.virial.term[FRICTION][XZ], 0.0);
      }
      // The normal contact term beside it: -(1/V) k delta r n (x) n, compressive on the diagonal.
      const double fn[3] = {-kK * kDelta * n[0], -kK * kDelta * n[1], -kK * kDelta * n[2]};
      const Stress ec = virial_of(n, fn);
      for (int c = 0; c < 6; ++c) ASSERT_NEAR(res.virial.term[CONTACT][c] / V, ec[c], 1e-12 * kK * kDelta / V);
      ASSERT_LT(ec[XX], 0.0);
    }
    const double s_step = cap / (kt * kU * kDt);
    EXPECT_NEAR(s_step, 106.67, 0.01);
  }
}

TEST(FrictionStress, SlidingAlongTheVorticityGivesOffDiagonalYTerms) {
  // Sliding along y: F_t = (0, F, 0), so only sigma_xy = (r/V) F nx / 2 and sigma_yz = (r/V) F nz / 2.
  const double n[3] = {0.6, 0.0, 0.8}, t[3] = {0.0, 1.0, 0.0};
  SlidingPair sp(n, t, false);
  PairForces forces(sp.ph, 1);
  PairForceResult res;
  for (int step = 1; step <= 200; ++step) res = forces.compute(sp.p, sp.box, sp.list, step, kDt, true);
  const double V = kL * kL * kL, r = 1 - kDelta, cap = kMu * kK * kDelta;
  const auto& f = res.virial.term[FRICTION];
  EXPECT_NEAR(f[XY] / V, r * cap * 0.6 / 2 / V, 1e-12 * cap);
  EXPECT_NEAR(f[YZ] / V, r * cap * 0.8 / 2 / V, 1e-12 * cap);
  for (int c : {XX, YY, ZZ, XZ}) EXPECT_NEAR(f[c], 0.0, 1e-12 * cap);
}
