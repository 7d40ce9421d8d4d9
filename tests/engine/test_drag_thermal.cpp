// Single-sphere Stokes drag and Langevin thermostat against model.md §10 items 4-6.
#include <Random123/philox.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "engine/errors.hpp"
#include "engine/thermal_noise.hpp"
#include "helpers.hpp"

using namespace thicken;
using namespace thicken::testing;

namespace {
InitialState one_particle(double L, double x, double y, double z) {
  InitialState st;
  st.L[0] = st.L[1] = st.L[2] = L;
  st.x = {x}, st.y = {y}, st.z = {z};
  return st;
}
}  // namespace

TEST(Drag, VelocityAndSpinRelaxExponentially) {
  Scene s = bare_scene();
  s.drag.eta0 = 1.0;
  s.integrator.dt = 1e-4;
  InitialState st = one_particle(6, 3, 3, 3);
  st.vx = {1.0}, st.vy = {0.0}, st.vz = {0.0};
  st.wx = {0.0}, st.wy = {2.0}, st.wz = {0.0};
  Simulation sim(s, st);
  const int steps = 1061;  // t = 0.1061 = one translational relaxation time m / zeta
  for (int k = 0; k < steps; ++k) sim.step(false);
  const double t = steps * 1e-4;
  EXPECT_NEAR(sim.particles().vx[0], std::exp(-3 * M_PI * t / 1.0), 1e-12);
  EXPECT_NEAR(sim.particles().wy[0], 2.0 * std::exp(-M_PI * t / 0.1), 1e-12);
  // m / zeta = 0.10610 and I / zeta_r = 0.031831 for eta0 = 1.
  EXPECT_NEAR(1.0 / (3 * M_PI), 0.10610, 1e-5);
}

TEST(Drag, TerminalVelocitiesUnderConstantForceAndTorque) {
  // F = 1 along x and T = 1 along z give v = F / (3 pi eta0), w = T / (pi eta0).
  Scene s = bare_scene();
  s.drag.eta0 = 2.0;
  s.integrator.dt = 1e-4;
  Simulation sim(s, one_particle(6, 3, 3, 3));
  auto& p = sim.mutable_particles();
  for (int k = 0; k < 20000; ++k) {
    p.fx[0] = 1.0, p.tz[0] = 1.0;  // an external load, held across the step
    sim.step(false);
    p.fx[0] = 1.0, p.tz[0] = 1.0;
  }
  // BAOAB's fixed point is v = (F dt/2m)(1+c)/(1-c) = F/zeta (1 + O((zeta dt/m)^2)).
  std::vector<double> v, w;
  sim.state_in_tag_order(v, 1);
  sim.state_in_tag_order(w, 2);
  EXPECT_NEAR(v[0] * 3 * M_PI * 2.0, 1.0, 1e-5);
  EXPECT_NEAR(w[2] * M_PI * 2.0, 1.0, 1e-5);
}

TEST(Drag, FreeSphereJoinsTheImposedFlow) {
  // Started at rest, v -> rate z x_hat and w -> (0, rate/2, 0) (model.md §10 item 6).
  Scene s = bare_scene();
  s.flow.rate = 2.0;
  s.drag.eta0 = 1.0;
  s.integrator.dt = 1e-4;
  InitialState st = one_particle(6, 3, 3, 2.5);
  st.vx = {0}, st.vy = {0}, st.vz = {0}, st.wx = {0}, st.wy = {0}, st.wz = {0};
  Simulation sim(s, st);
  for (int k = 0; k < 40000; ++k) sim.step(false);  // t = 4 = 38 m/zeta
  const auto& p = sim.particles();
  EXPECT_NEAR(p.vx[0], 2.0 * p.z[0], 1e-9);
  EXPECT_NEAR(p.wy[0], 1.0, 1e-9);
}

namespace {
// Non-interacting Brownian spheres: <m v_a^2> = kT, <I w_a^2> = kT, MSD -> 6 D t with D = kT/zeta.
void check_equipartition_and_diffusion(const char* noise) {
  Scene s = bare_scene();
  s.thermal.noise = noise;
  s.drag.eta0 = 1.0;
  s.thermal.kT = 1.0;
  s.integrator.dt = 2e-3;
  s.system.seed = 7;
  InitialState st = jittered_lattice(10, 0.05, 0.0, 1);  // 1000 dilute particles, contacts off anyway
  Simulation sim(s, st);
  const std::size_t n = st.x.size();
  std::vector<double> ux(n, 0), uy(n, 0), uz(n, 0), px(n), py(n), pz(n);
  auto snapshot_pos = [&](std::vector<double>& out) { sim.state_in_tag_order(out, 0); };
  std::vector<double> prev, cur, vel, spin;
  snapshot_pos(prev);
  for (int k = 0; k < 500; ++k) sim.step(false);  // equilibrate: 500 dt = 9 m/zeta
  snapshot_pos(prev);
  double v2 = 0, w2 = 0;
  int samples = 0;
  const int steps = 4000;  // t = 8 = 75 m/zeta
  const double L = st.L[0];
  for (int k = 0; k < steps; ++k) {
    sim.step(false);
    snapshot_pos(cur);
    for (std::size_t i = 0; i < n; ++i) {  // unwrap: per-step displacements are far below L/2
      double d[3];
      for (int a = 0; a < 3; ++a) {
        d[a] = cur[3 * i + a] - prev[3 * i + a];
        d[a] -= L * std::nearbyint(d[a] / L);
      }
      ux[i] += d[0], uy[i] += d[1], uz[i] += d[2];
    }
    prev.swap(cur);
    if (k % 20 == 0) {
      sim.state_in_tag_order(vel, 1);
      sim.state_in_tag_order(spin, 2);
      for (std::size_t i = 0; i < 3 * n; ++i) v2 += vel[i] * vel[i], w2 += spin[i] * spin[i];
      ++samples;
    }
  }
  const double mv2 = v2 / (3.0 * samples * n);        // per component: kT / m = 1
  const double iw2 = 0.1 * w2 / (3.0 * samples * n);  // per component: kT = 1
  // 200 samples 20 steps (t = 0.04) apart of 3000 components each. The exact O step makes v an OU
  // process: successive samples of v^2 correlate by rho = exp(-2 zeta t/m) = 0.47 (w^2: exp(-2
  // zeta_r t/I) = 0.081), so the 6e5 draws count as 6e5 (1 - rho)/(1 + rho) = 2.2e5 (5.1e5)
  // independent ones, each of variance 2 (kT)^2 (Gaussian; the uniform noise's is slightly less):
  // sigma = 0.0030 (0.0020). The bands are 3.5 sigma.
  EXPECT_NEAR(mv2, 1.0, 0.0106);
  EXPECT_NEAR(iw2, 1.0, 0.0070);
  double msd = 0;
  for (std::size_t i = 0; i < n; ++i) msd += ux[i] * ux[i] + uy[i] * uy[i] + uz[i] * uz[i];
  msd /= n;
  const double t = steps * 2e-3, tau = 1.0 / (3 * M_PI), D = 1.0 / (3 * M_PI);
  // Langevin MSD = 6 D (t - tau (1 - exp(-t / tau))); the 3n displacement components are
  // independent Gaussians, so the relative error of their mean square is sqrt(2/(3n)) = 2.6 %; the
  // band is 3.5 of those.
  const double expect = 6 * D * (t - tau * (1 - std::exp(-t / tau)));
  EXPECT_NEAR(msd / expect, 1.0, 3.5 * std::sqrt(2.0 / (3.0 * n)));
}
}  // namespace

TEST(Thermal, EquipartitionAndDiffusionUniformNoise) { check_equipartition_and_diffusion("uniform"); }
TEST(Thermal, EquipartitionAndDiffusionGaussianNoise) { check_equipartition_and_diffusion("gaussian"); }

TEST(Drag, ChangingTheTimeStepMidRunKeepsTimeAndVelocities) {
  // The dt/2 check continues from a state: time must go on from where it was, and the velocity
  // follow exp(-zeta t / m) across the switch.
  Scene s = bare_scene();
  s.drag.eta0 = 1.0;
  s.integrator.dt = 1e-4;
  InitialState st = one_particle(6, 3, 3, 3);
  st.vx = {1.0}, st.vy = {0.0}, st.vz = {0.0};
  Simulation sim(s, st);
  for (int k = 0; k < 500; ++k) sim.step(false);
  sim.set_time_step(0.5e-4);
  for (int k = 0; k < 600; ++k) sim.step(false);
  const double t = 500 * 1e-4 + 600 * 0.5e-4;
  EXPECT_NEAR(sim.time(), t, 1e-15);
  std::vector<double> v;
  sim.state_in_tag_order(v, 1);
  EXPECT_NEAR(v[0], std::exp(-3 * M_PI * t), 1e-12);
}

TEST(BlowUpGuard, NonFiniteVelocityStopsTheRunWithItsStep) {
  // Without lubrication a NaN velocity would not reach any force: the integrator itself must see it.
  Scene s = bare_scene();
  s.drag.eta0 = 1.0;
  Simulation sim(s, jittered_lattice(6, 0.05, 0.0, 1));
  sim.step(false);
  sim.mutable_particles().vx[3] = std::nan("");
  try {
    sim.step(false);
    FAIL() << "no NumericalError";
  } catch (const NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("step 2"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("integrator.dt"), std::string::npos) << e.what();
  }
}

TEST(Thermal, BatchedPhiloxEqualsRandom123) {
  // The passes' vectorisable Philox4x32-10 gives call 0 of words() bit for bit, and words() is the
  // library's Philox4x32 with the documented key and counters (engine/thermal_noise.hpp).
  constexpr std::uint32_t kSeed = 987654321;
  const ThermalNoise noise(kSeed, NoiseConsumer::pair);
  const r123::Philox4x32 philox;
  const r123::Philox4x32::key_type key = {{kSeed, static_cast<std::uint32_t>(NoiseConsumer::pair)}};
  std::mt19937_64 rng(3);
  constexpr int kCount = 1011;  // 63 blocks of 16, one of 8 and a scalar tail of 3
  std::vector<std::uint64_t> ctr(kCount), w0(kCount), w1(kCount);
  for (auto& c : ctr) c = rng();
  ctr[0] = 0, ctr[1] = ~std::uint64_t(0);
  // Steps up to ~0 (beyond 2^63 the counter drops the top bit, but both paths must still agree) and
  // across the 32-bit boundary, where step moves from counter word 2 to word 3.
  for (std::uint64_t step : {std::uint64_t(0), std::uint64_t(17), ~std::uint64_t(0), rng(), std::uint64_t(0xffffffff),
                             std::uint64_t(1) << 32}) {
    noise.words128_batch(step, ctr.data(), kCount, w0.data(), w1.data());
    for (int m = 0; m < kCount; ++m) {
      const auto a = static_cast<std::uint32_t>(ctr[m] >> 32), b = static_cast<std::uint32_t>(ctr[m]);
      std::uint64_t w[4];
      noise.words(step, a, b, w);
      ASSERT_EQ(w0[m], w[0]) << m;
      ASSERT_EQ(w1[m], w[1]) << m;
      for (std::uint32_t call = 0; call < 2; ++call) {
        const r123::Philox4x32::ctr_type c = {
            {a, b, static_cast<std::uint32_t>(step), static_cast<std::uint32_t>(step >> 32) << 1 | call}};
        const auto r = philox(c, key);
        ASSERT_EQ(w[2 * call], std::uint64_t(r[1]) << 32 | r[0]) << m << " call " << call;
        ASSERT_EQ(w[2 * call + 1], std::uint64_t(r[3]) << 32 | r[2]) << m << " call " << call;
      }
      // unit8's uniform numbers are the batch's bits, field by field.
      double g[8];
      noise.unit8(step, a, b, g);
      for (int k = 0; k < 8; ++k)
        ASSERT_EQ(g[k], ThermalNoise::uniform16(k < 4 ? w0[m] : w1[m], k % 4)) << m << " " << k;
    }
  }
}

TEST(Thermal, SixteenBitUniformHasUnitVarianceAndZeroMean) {
  // Over all 2^16 fields the numbers are equally spaced in (-sqrt 3, sqrt 3): mean exactly 0 and
  // variance (N^2 - 1) / N^2 = 1 - 2^-32 for N = 2^16 levels. Each field of a word is its own.
  double sum = 0, sum2 = 0, lo = 1e9, hi = -1e9;
  for (std::uint64_t u = 0; u < 65536; ++u) {
    const double g = ThermalNoise::uniform16(u << 32 | 0xabcdU, 2);
    ASSERT_EQ(g, ThermalNoise::uniform16(u, 0));
    ASSERT_EQ(g, -ThermalNoise::uniform16(65535 - u, 0)) << u;  // symmetric: the mean is exactly 0
    sum += g, sum2 += g * g, lo = std::min(lo, g), hi = std::max(hi, g);
  }
  EXPECT_NEAR(sum / 65536, 0.0, 1e-15);
  EXPECT_NEAR(sum2 / 65536, 1.0 - std::ldexp(1.0, -32), 1e-13);
  EXPECT_GT(lo, -std::sqrt(3.0));
  EXPECT_LT(hi, std::sqrt(3.0));
  EXPECT_NEAR(hi - lo, 2 * std::sqrt(3.0) * (1 - 1.0 / 65536), 1e-12);
}

TEST(Thermal, SeedMustFitTheKeyWord) {
  // The key holds 32 bits of the seed: a larger one would silently repeat a smaller seed's noise.
  EXPECT_NO_THROW(ThermalNoise(0xffffffffULL, NoiseConsumer::particle));
  try {
    ThermalNoise(std::uint64_t(1) << 32, NoiseConsumer::particle);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("system.seed"), std::string::npos) << e.what();
  }
}
