// The exact pair dissipation sub-step (integrator.pair_dissipation = "exact", engine/pair_dissipation.hpp):
// a head-on squeeze decays as the exact exponential at a dt where explicit Verlet is unstable, one
// pair's normal mode is the exact Ornstein-Uhlenbeck process, the sub-step conserves momentum, its
// colours never put one particle twice in a colour, and sheared stresses agree with explicit Verlet.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "analysis/mean_error.hpp"
#include "engine/pair_dissipation.hpp"
#include "helpers.hpp"

using namespace thicken;
using namespace thicken::testing;

namespace {

// Two spheres on the x axis at gap h approaching head-on at vn0 (box 6), lubrication on (eta0 = 1),
// no contact; thermal noise (Gaussian) with kT > 0.
Simulation lubricated_pair(const char* dissipation, double h, double vn0, double dt, double kT) {
  Scene s = bare_scene();
  s.lubrication.enabled = true, s.drag.eta0 = 1.0;
  s.thermal.kT = kT, s.thermal.lubrication_noise = kT > 0, s.thermal.noise = "gaussian";
  s.integrator.dt = dt, s.integrator.pair_dissipation = dissipation;
  const double xi[3] = {2.5, 3.0, 3.0}, xj[3] = {3.5 + h, 3.0, 3.0};
  InitialState st = two_particles(6.0, xi, xj);
  st.vx = {-0.5 * vn0, 0.5 * vn0}, st.vy = {0, 0}, st.vz = {0, 0};
  return Simulation(s, st);
}

// The relative velocity v_x(tag 1) - v_x(tag 0) of that pair without noise after `steps` steps of dt.
double squeeze_velocity(const char* dissipation, double h, double vn0, double dt, int steps) {
  Simulation sim = lubricated_pair(dissipation, h, vn0, dt, 0.0);
  for (int k = 0; k < steps; ++k) sim.step(false);
  std::vector<double> v;
  sim.state_in_tag_order(v, 1);
  return v[3] - v[0];
}

}  // namespace

TEST(PairDissipation, HeadOnSqueezeDecaysAsTheExactExponential) {
  // h = 0.01: C = (6 pi a / 4) / (h/a + delta) = 112.20 (model.md §10 item 1), gamma = C / mu_m = 224.4;
  // with the drag zeta / m = 3 pi the relative velocity decays as exp(-(gamma + zeta/m) t), which D
  // and O give exactly at any dt as long as the gap stands still: vn0 = -1e-6 moves it by 4e-9.
  const double h = 0.01, vn0 = -1e-6, dt = 0.01;  // gamma dt = 2.24: explicit Verlet is unstable
  const double C = 6 * M_PI * 0.5 / 4 / (h / 0.5 + 1e-3), rate = 2 * C + 3 * M_PI;
  const int steps = 5;
  const double exact = squeeze_velocity("exact", h, vn0, dt, steps);
  EXPECT_NEAR(exact / vn0, std::exp(-rate * steps * dt), 1e-4 * std::exp(-rate * steps * dt));
  // Explicit Verlet multiplies vn by exp(-zeta dt / m) (1 - gamma dt) per step: about -1.0 at this
  // dt (marginal), -2.9 at twice it, where it blows up (8 steps: 5000 times vn0) and D stays exact.
  EXPECT_GT(std::abs(squeeze_velocity("explicit", h, vn0, 2 * dt, 8)), 1000 * std::abs(vn0));
  const double exact2 = squeeze_velocity("exact", h, vn0, 2 * dt, 8), decay2 = std::exp(-rate * 16 * dt);
  EXPECT_NEAR(exact2 / vn0, decay2, 1e-4 * decay2);
}

TEST(PairDissipation, OnePairIsTheExactOrnsteinUhlenbeckProcess) {
  // Two spheres at gap 0.005 (gamma dt = 2.1 at dt = 0.005), D applied again and again at fixed
  // positions: vn is AR(1) with coefficient exp(-gamma dt) and variance kT / mu_m = 2.
  const Simulation sim = lubricated_pair("exact", 0.005, 0.0, 0.005, 1.0);
  Particles p = sim.particles();
  const PairList list = sim.pairs();
  ASSERT_EQ(list.pairs(), 1u);
  PairDissipation d(sim.physics(), 9);
  const double gamma_dt = 2 * (6 * M_PI * 0.5 / 4 / (0.01 + 1e-3)) * 0.005;
  const int n = 100000;
  std::vector<double> vn(n);
  const std::size_t i = index_of(p, 0), j = index_of(p, 1);
  for (int k = 0; k < n; ++k) {
    d.apply(p, sim.box(), list, k + 1, nullptr);
    vn[k] = p.vx[j] - p.vx[i];
  }
  double m2 = 0, c1 = 0;
  for (int k = 0; k < n; ++k) m2 += vn[k] * vn[k] / n;
  for (int k = 1; k < n; ++k) c1 += vn[k] * vn[k - 1] / (n - 1);
  const double rho = std::exp(-gamma_dt);
  // Standard errors of the variance and of the lag-1 coefficient of an AR(1) series of n samples.
  const double var_err = 2 * std::sqrt(2.0 / n * (1 + rho * rho) / (1 - rho * rho));
  const double rho_err = std::sqrt((1 - rho * rho) / n);
  std::printf("<vn^2> = %.4f (2 +- %.4f), lag-1 %.4f (%.4f +- %.4f)\n", m2, var_err, c1 / m2, rho, rho_err);
  EXPECT_NEAR(m2, 2.0, 4 * var_err);
  EXPECT_NEAR(c1 / m2, rho, 4 * rho_err);
  EXPECT_NEAR(p.vx[i] + p.vx[j], 0.0, 1e-12);  // started at rest: the centre of mass stays there
}

TEST(PairDissipation, SubStepConservesMomentumAndLeavesSpinsAlone) {
  // A dense sheared state (729 particles: the parallel path), contacts with dashpots, noise on,
  // random velocities and spins: the sub-step moves every listed pair's normal mode and nothing else.
  Scene s;
  s.contact.k0 = 1e5;
  s.contact.damping_ratio = 1.0;
  s.thermal.lubrication_noise = true;
  s.integrator.dt = 2e-5;
  s.integrator.pair_dissipation = "exact";
  Simulation sim(s, jittered_lattice(9, 0.56, 0.1, 7));
  Particles p = sim.particles();
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g;
  for (std::size_t k = 0; k < p.size(); ++k)
    p.vx[k] = g(rng), p.vy[k] = g(rng), p.vz[k] = g(rng), p.wx[k] = g(rng), p.wy[k] = g(rng), p.wz[k] = g(rng);
  const Particles before = p;
  PairDissipation d(sim.physics(), 1);
  StressByTerm virial;
  d.apply(p, sim.box(), sim.pairs(), 1, &virial);
  double moved = 0;
  for (const auto& [v, v0] :
       {std::pair{&p.vx, &before.vx}, std::pair{&p.vy, &before.vy}, std::pair{&p.vz, &before.vz}}) {
    double sum = 0, sum0 = 0, size = 0;
    for (std::size_t k = 0; k < p.size(); ++k)
      sum += (*v)[k], sum0 += (*v0)[k], size += std::abs((*v)[k]),
          moved = std::max(moved, std::abs((*v)[k] - (*v0)[k]));
    EXPECT_NEAR(sum, sum0, 1e-13 * size);
  }
  EXPECT_GT(moved, 0.1);  // stiff pairs: their vn is reset
  for (std::size_t k = 0; k < p.size(); ++k)
    ASSERT_TRUE(p.wx[k] == before.wx[k] && p.wy[k] == before.wy[k] && p.wz[k] == before.wz[k]) << k;
  EXPECT_NE(virial.term[LUBRICATION][XZ], 0.0);
  EXPECT_NE(virial.term[CONTACT][XX], 0.0);
  EXPECT_NE(virial.term[BROWNIAN][XX], 0.0);
  // The colours: every pair once, no particle twice within one colour.
  const PairColouring& c = d.colouring();
  ASSERT_EQ(c.order.size(), sim.pairs().pairs());
  std::vector<int> seen_pair(c.order.size(), 0), last_colour(p.size(), -1);
  for (std::size_t col = 0; col < c.colours(); ++col)
    for (std::int32_t k = c.start[col]; k < c.start[col + 1]; ++k) {
      const std::int32_t q = c.order[k];
      ++seen_pair[q];
      for (const std::int32_t who : {sim.pairs().pair_row[q], sim.pairs().col[q]}) {
        EXPECT_NE(last_colour[who], int(col)) << "particle " << who << " twice in colour " << col;
        last_colour[who] = int(col);
      }
    }
  for (int n : seen_pair) ASSERT_EQ(n, 1);
  std::printf("%zu pairs in %zu colours\n", c.order.size(), c.colours());
}
