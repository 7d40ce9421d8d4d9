// Fluctuation-dissipation of the pair noise in the default integrator (BAOAB velocity Verlet): a
// dense lubricated suspension at rest, with drag noise and pair noise, must sit at
// <m v_a^2> = <I w_a^2> = kT (I = m d^2 / 10). At phi = 0.5 nearly every particle has lubricated
// neighbours, and the squeeze resistance near contact (up to 2356 eta0) far exceeds the drag (9.4
// eta0): most of the dissipation, and so of the heating, goes through the pair modes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "engine/packing.hpp"
#include "helpers.hpp"

using namespace thicken;
using namespace thicken::testing;

namespace {

struct Temperatures {
  double tv, tv_err, tw, tw_err, contacts, contacts_err;
};

// Mean of x and its standard error from `blocks` block means (blocks much longer than the
// correlation time of x: their means are independent).
void block_mean(const std::vector<double>& x, int blocks, double& mean, double& err) {
  const std::size_t len = x.size() / blocks;
  std::vector<double> b(blocks, 0.0);
  mean = 0;
  for (int k = 0; k < blocks; ++k) {
    for (std::size_t q = 0; q < len; ++q) b[k] += x[k * len + q] / len;
    mean += b[k] / blocks;
  }
  double s2 = 0;
  for (double v : b) s2 += (v - mean) * (v - mean);
  err = std::sqrt(s2 / (blocks - 1) / blocks);
}

// 500 spheres packed at phi = 0.5, at rest (rate 0, so contact.k is given: k0 rate = 0), every
// dissipative term and both noises on; dt auto (2.1e-5, the squeeze-dashpot cap). Started at
// v = w = 0, equilibrated for t = 0.3 (2.8 m/zeta; the pair modes relax far faster), then per-particle
// kinetic temperatures sampled every 0.01 for t = 3.
// With dissipation = "exact" the normal dashpots are integrated in the exact sub-step; fixed_dt > 0
// sets the time step instead of auto.
Temperatures run_at_rest(double mu, double damping_ratio = 0.0, const char* dissipation = "explicit",
                         double fixed_dt = 0) {
  const int N = 500;
  const InitialState st = packed(N, 0.5, 3);
  Scene s;
  s.flow.rate = 0.0;
  s.contact.k = 1e4;
  s.contact.mu = mu;
  s.contact.damping_ratio = damping_ratio;
  s.drag.eta0 = 1.0;
  s.thermal.kT = 1.0;
  s.thermal.lubrication_noise = true;
  s.system.seed = 4;
  s.integrator.pair_dissipation = dissipation;
  s.integrator.dt = fixed_dt;
  Simulation sim(s, st);
  const double dt = sim.dt();
  const int every = static_cast<int>(0.01 / dt), samples = 300;
  for (int k = 0; k < static_cast<int>(0.3 / dt); ++k) sim.step(false);
  std::vector<double> tv, tw, v, w, contacts;
  for (int m = 0; m < samples; ++m) {
    for (int k = 0; k < every; ++k) sim.step(false);
    sim.state_in_tag_order(v, 1);  // full-step velocities
    sim.state_in_tag_order(w, 2);
    double a = 0, b = 0;
    for (double x : v) a += x * x;
    for (double x : w) b += 0.1 * x * x;
    tv.push_back(a / (3.0 * N));
    tw.push_back(b / (3.0 * N));
    contacts.push_back(2.0 * static_cast<double>(sim.last_forces().contacts) / N);
  }
  // The sample temperatures (sd 0.037 = sqrt(2 / 1500), as for independent Gaussian velocities)
  // are correlated over ~0.015 (measured: autocorrelation 0.38 at lag 0.005, 0.18 at 0.01, below
  // 0.1 from 0.03); 15 blocks of t = 0.2 each are independent, so their spread gives the error.
  Temperatures t{};
  block_mean(tv, 15, t.tv, t.tv_err);
  block_mean(tw, 15, t.tw, t.tw_err);
  block_mean(contacts, 15, t.contacts, t.contacts_err);
  return t;
}

}  // namespace

TEST(PairNoise, DenseLubricatedSuspensionAtRestKeepsEquipartition) {
  // Frictionless (mu = 0), so that every dissipative force has its noise. The band is 3.5 standard
  // errors (about 0.01); the errors themselves must stay below 0.004, so that a 5 % error in the
  // pair noise's amplitude (10 % in the temperature of the pair modes, which carry most of the
  // dissipation) is far outside the band.
  const Temperatures t = run_at_rest(0.0);
  std::printf("<m v_a^2> = %.4f +- %.4f, <I w_a^2> = %.4f +- %.4f kT, %.2f contacts per particle\n", t.tv, t.tv_err,
              t.tw, t.tw_err, t.contacts);
  EXPECT_GT(t.contacts, 0.5);  // dense: contacts everywhere, lubricated neighbours everywhere
  EXPECT_LT(t.tv_err, 0.004);
  EXPECT_LT(t.tw_err, 0.004);
  EXPECT_NEAR(t.tv, 1.0, 3.5 * t.tv_err) << "<m v_a^2> / kT";
  EXPECT_NEAR(t.tw, 1.0, 3.5 * t.tw_err) << "<I w_a^2> / kT";
}

// A contact dashpot (damping ratio 20: 2828 eta0 on each touching pair, more than the squeeze
// resistance at contact) dissipates through its own noise, which rides on the squeeze mode's: the
// suspension keeps equipartition as without it.
TEST(PairNoise, ContactDashpotKeepsEquipartition) {
  const Temperatures t = run_at_rest(0.0, 20.0);
  std::printf("<m v_a^2> = %.4f +- %.4f, <I w_a^2> = %.4f +- %.4f kT, %.2f contacts per particle\n", t.tv, t.tv_err,
              t.tw, t.tw_err, t.contacts);
  EXPECT_GT(t.contacts, 0.5);
  EXPECT_LT(t.tv_err, 0.004);
  EXPECT_NEAR(t.tv, 1.0, 3.5 * t.tv_err) << "<m v_a^2> / kT";
  EXPECT_NEAR(t.tw, 1.0, 3.5 * t.tw_err) << "<I w_a^2> / kT";
}

// The same suspension with Coulomb friction (mu = 1), the paper's model, does not keep equipartition:
// the tangential springs dissipate (slip at the Coulomb cap, and the energy a spring holds when its
// contact opens) and neither the paper's model nor the LAMMPS peer (gran/hooke/history) gives them a
// noise. So the suspension at rest runs colder than kT, the spins more than the centres (friction
// acts on the spins through the contact lever arm). Measured: <m v_a^2> = 0.9775 +- 0.0029 and
// <I w_a^2> = 0.9530 +- 0.0028 kT; at dt = 1e-5 the same (not a time-step error); 0.994 and 0.987 at
// mu = 10 (little slip: the springs that die), 0.993 and 0.985 at mu = 0.1; 1.000 and 1.001 at mu = 0
// (the test above). The test holds that deficit: below kT by more than 3.5 errors, spins colder than
// centres, and within 4 % and 8 % (a friction or drag sign error, or a lost noise, moves it far more).
// docs/validation.md "Equipartition with friction" says what it means for the results.
TEST(PairNoise, FrictionalSuspensionAtRestRunsColderByTheFrictionalLoss) {
  const Temperatures t = run_at_rest(1.0);
  std::printf("<m v_a^2> = %.4f +- %.4f, <I w_a^2> = %.4f +- %.4f kT\n", t.tv, t.tv_err, t.tw, t.tw_err);
  EXPECT_LT(t.tv, 1.0 - 3.5 * t.tv_err) << "<m v_a^2> / kT: friction dissipates without noise";
  EXPECT_LT(t.tw, 1.0 - 3.5 * t.tw_err) << "<I w_a^2> / kT";
  EXPECT_LT(t.tw, t.tv - 3.5 * std::hypot(t.tv_err, t.tw_err)) << "the spins lose more than the centres";
  EXPECT_GT(t.tv, 0.96) << "<m v_a^2> / kT";
  EXPECT_GT(t.tw, 0.92) << "<I w_a^2> / kT";
}

// The exact pair dissipation (integrator.pair_dissipation = "exact") at 5 times the explicit
// dashpot bound (dt 1e-4 against 2.05e-5 with a critical dashpot, c_dash = 141): the squeeze and
// dashpot modes are solved exactly with their noise, so the suspension keeps kT, and its structure
// (contacts per particle, which at rest depend on the springs and kT alone) is that of explicit
// Verlet at its auto dt. Explicit Verlet at 1e-4 keeps kT too but not the structure: its stiff
// modes, lagging by a step, push the pairs apart (measured 0.71 against 0.91 contacts per particle;
// 0.82 at 5.1e-5, 0.50 at 2e-4, where exact gives 0.93 +- 0.02 but spins 0.6 % cold, 3 errors: the
// shear modes, still explicit, lag too).
TEST(PairNoise, ExactPairDissipationKeepsEquipartitionAndStructureFarAboveTheDashpotBound) {
  const Temperatures t = run_at_rest(0.0, 1.0, "exact", 1e-4);
  const Temperatures ref = run_at_rest(0.0, 1.0);
  const Temperatures lagged = run_at_rest(0.0, 1.0, "explicit", 1e-4);
  std::printf("exact: <m v_a^2> = %.4f +- %.4f, <I w_a^2> = %.4f +- %.4f kT, contacts %.4f +- %.4f\n", t.tv, t.tv_err,
              t.tw, t.tw_err, t.contacts, t.contacts_err);
  std::printf("explicit at auto dt: contacts %.4f +- %.4f; at 1e-4: %.4f +- %.4f\n", ref.contacts, ref.contacts_err,
              lagged.contacts, lagged.contacts_err);
  EXPECT_LT(t.tv_err, 0.004);
  EXPECT_LT(t.tw_err, 0.004);
  EXPECT_NEAR(t.tv, 1.0, 3.5 * t.tv_err) << "<m v_a^2> / kT";
  EXPECT_NEAR(t.tw, 1.0, 3.5 * t.tw_err) << "<I w_a^2> / kT";
  const double sigma = std::hypot(t.contacts_err, ref.contacts_err);
  EXPECT_NEAR(t.contacts, ref.contacts, 3.5 * sigma) << "contacts per particle";
  EXPECT_GT(ref.contacts - lagged.contacts, 3.5 * std::hypot(ref.contacts_err, lagged.contacts_err))
      << "explicit Verlet at this dt loses contacts (the check can fail)";
}
