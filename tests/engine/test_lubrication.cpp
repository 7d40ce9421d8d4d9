// Lubrication forces at given gaps against model.md §10 items 1 and 2.
#include <gtest/gtest.h>

#include <cmath>

#include "helpers.hpp"

using namespace thicken;
using namespace thicken::testing;

namespace {

// Two spheres along x with gap h, i moving with vi and j with vj; returns the pair force on i (tag 0).
struct PairResult {
  double f[3], ti[3], tj[3];
};
PairResult lub_pair(double h, const double vi[3], const double vj[3], const double wi[3], const double wj[3],
                    Scene s = bare_scene()) {
  s.lubrication.enabled = true;
  s.drag.eta0 = 1.0;
  const double a[3] = {3.0, 4.0, 4.0}, b[3] = {4.0 + h, 4.0, 4.0};
  Simulation sim(s, two_particles(8.0, a, b));
  auto& p = sim.mutable_particles();
  const std::size_t i = index_of(p, 0), j = index_of(p, 1);
  p.vx[i] = vi[0], p.vy[i] = vi[1], p.vz[i] = vi[2];
  p.vx[j] = vj[0], p.vy[j] = vj[1], p.vz[j] = vj[2];
  p.wx[i] = wi[0], p.wy[i] = wi[1], p.wz[i] = wi[2];
  p.wx[j] = wj[0], p.wy[j] = wj[1], p.wz[j] = wj[2];
  sim.refresh();
  const auto& q = sim.particles();
  const std::size_t ii = index_of(q, 0), jj = index_of(q, 1);
  return {{q.fx[ii], q.fy[ii], q.fz[ii]}, {q.tx[ii], q.ty[ii], q.tz[ii]}, {q.tx[jj], q.ty[jj], q.tz[jj]}};
}

const double zero[3] = {0, 0, 0};

double squeeze(double h, Scene s = bare_scene()) {
  const double vi[3] = {0.5, 0, 0}, vj[3] = {-0.5, 0, 0};  // approach speed 1
  return lub_pair(h, vi, vj, zero, zero, s).f[0];
}

}  // namespace

TEST(Lubrication, SqueezeForceAtGaps) {
  // F = (3 pi / 2) eta0 a^2 / (h + delta a), pushing the approaching spheres apart (-x on i).
  EXPECT_NEAR(squeeze(0.05), -23.33, 0.01);
  EXPECT_NEAR(squeeze(0.01), -112.20, 0.01);
  EXPECT_NEAR(squeeze(0.001), -785.40, 0.01);
  EXPECT_NEAR(squeeze(0.0), -2356.19, 0.01);
}

TEST(Lubrication, SqueezeWithoutRegularisationAndLammpsLogTerm) {
  Scene s = bare_scene();
  s.lubrication.delta = 1e-12;
  EXPECT_NEAR(squeeze(0.01, s), -117.81, 0.01);
  s.lubrication.squeeze_log = true;  // 6 pi a (1/(4 xi) + 9/40 log(1/xi)) at xi = 0.02
  EXPECT_NEAR(squeeze(0.01, s), -126.11, 0.01);
}

TEST(Lubrication, NoForceBeyondCutoff) {
  // max_gap = 0.5 in xi = h / a: h = 0.26 is outside, h = 0.24 inside.
  EXPECT_EQ(squeeze(0.26), 0.0);
  EXPECT_LT(squeeze(0.24), -2.0);
}

TEST(Lubrication, ShearModeForceAndTorques) {
  // j slides along +y at unit speed: F = pi eta0 a log(1/(xi + delta)) along +y on i.
  const double vj[3] = {0, 1, 0};
  for (auto [h, expect] : {std::pair{0.01, 6.068}, std::pair{0.05, 3.601}, std::pair{0.0, 10.851}}) {
    const auto r = lub_pair(h, zero, vj, zero, zero);
    EXPECT_NEAR(r.f[1], expect, 2e-3) << "h = " << h;
    EXPECT_NEAR(r.f[0], 0.0, 1e-12);
    // Torque a n x F with n = +x: along +z, the same on both spheres.
    EXPECT_NEAR(r.ti[2], 0.5 * r.f[1], 1e-12);
    EXPECT_NEAR(r.tj[2], 0.5 * r.f[1], 1e-12);
  }
}

TEST(Lubrication, RollingWithoutSlipGivesNoShearForce) {
  // Counter-rotating gears: w_i = -w_j about z with v = 0 gives surface velocities that cancel
  // in du = dv - a (w_i + w_j) x n, so the shear mode is silent; only the pump torque acts.
  const double wi[3] = {0, 0, 1}, wj[3] = {0, 0, -1};
  const auto r = lub_pair(0.01, zero, zero, wi, wj);
  EXPECT_NEAR(r.f[0], 0.0, 1e-12);
  EXPECT_NEAR(r.f[1], 0.0, 1e-12);
  // Pump torque -6 pi eta0 (a^3 L / 10) (w_i - w_j) on i (Jeffrey-Onishi, model.md §1.1).
  const double L = std::log(1.0 / (0.02 + 1e-3));
  const double cp = 6 * M_PI * 0.125 * L / 10;
  EXPECT_NEAR(r.ti[2], -cp * 2.0, 1e-9);
  EXPECT_NEAR(r.tj[2], +cp * 2.0, 1e-9);
}
