// The Brownian stress of the overdamped midpoint step (docs/numerics.md, "Overdamped Brownian
// stress"): on a soft, low-Stokes Brownian scene the overdamped integrator, whose stress needs the
// drift term, gives the relative viscosity of inertial Verlet, whose stress needs none.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <random>

#include "analysis/mean_error.hpp"
#include "engine/packing.hpp"
#include "engine/pair_forces.hpp"
#include "engine/resistance.hpp"
#include "engine/simulation.hpp"
#include "helpers.hpp"

using namespace thicken;

namespace {

// N = 100 at phi 0.35, kT = 1, rate 0.2, eta0 = 4.1 (zeta = 3 pi eta0 = 38.6): Stokes number
// m rate / zeta = 0.005 and Peclet number zeta a^2 rate / kT = 1.9, so that the Brownian stress
// matters and inertia does not. Soft frictionless contacts (k a^2 / kT = 400) and lubrication
// regularised at delta = 0.02, whose squeeze resistance at contact C0 = 6 pi eta0 a / (4 delta) =
// 12.5 zeta makes the contacts overdamped (m k / (2 C0)^2 = 0.002); Verlet's dt (auto) is then the
// dashpot limit, 1e-4.
Scene brownian_scene(const std::string& type) {
  Scene s;
  s.flow.rate = 0.2;
  s.contact.k = 1600.0;
  s.contact.mu = 0.0;
  s.lubrication.delta = 0.02;
  s.drag.eta0 = 4.1;
  s.thermal.kT = 1.0;
  s.thermal.lubrication_noise = true;
  s.integrator.type = type;
  if (type == "overdamped") {
    // dt: a lubricated contact relaxes in (zeta + 2 C0) / (2 k) = 0.31, 80 steps; the Brownian
    // step of a pair's gap at contact, sqrt(2 kT dt 2 / (zeta + 2 C0)) = 0.004, is 0.4 of the
    // lubrication's length delta a (dt/2 and dt/4 give the same eta_r within the errors,
    // docs/numerics.md). A larger skin than the default: the free Brownian step, 0.014 d, would use
    // up 0.05 in a few steps.
    s.integrator.dt = 4e-3;
    s.integrator.tolerance = 1e-5;
    s.integrator.skin = 0.15;
  }
  return s;
}

// One thread (the budget of this test is one core), restored afterwards; the engine gives the same
// bits for any thread count.
struct OneThread {
  int saved = omp_get_max_threads();
  OneThread() { omp_set_num_threads(1); }
  ~OneThread() { omp_set_num_threads(saved); }
};

struct Viscosity {
  double mean = 0, error = 0;  // eta_r and its error (analysis/mean_error.hpp)
  double brownian = 0;         // the mean of the Brownian term's part of eta_r
};

// eta_r as `thicken run` samples it: the stress of every `stress_every`-th step and of each sample's
// last step averaged over each 0.01 of strain, the mean over the samples after strain 1 and its
// error from its autocorrelation time (analysis/mean_error.hpp, the estimator of /summary).
Viscosity measure(const std::string& type, std::uint64_t seed, double strain, int stress_every) {
  Scene s = brownian_scene(type);
  s.system.seed = seed;
  Simulation sim(s, thicken::testing::packed(100, 0.35, seed));
  const Physics& ph = sim.physics();
  const auto steps = static_cast<std::uint64_t>(std::ceil(strain / ph.strain_per_step()));
  const auto per_sample = static_cast<std::uint64_t>(std::llround(0.01 / ph.strain_per_step()));
  std::vector<double> eta;
  double brownian = 0;
  StressByTerm acc;
  int count = 0;
  for (std::uint64_t k = 1; k <= steps; ++k) {
    const bool sample = k % per_sample == 0;
    const bool want = sample || k % stress_every == 0;
    sim.step(want, &acc);
    count += want;
    if (sample) {
      acc.scale(1.0 / count);
      if (sim.strain() > 1.0) {
        eta.push_back(ph.eta_r(acc.total()[XZ]));
        brownian += ph.eta_r(acc.term[BROWNIAN][XZ]);
      }
      acc = StressByTerm{};
      count = 0;
    }
  }
  const analysis::MeanEstimate b = analysis::estimate_mean(eta);
  return {b.mean, b.error, brownian / double(eta.size())};
}

}  // namespace

TEST(OverdampedStress, ResistanceMatrixGivesTheLubricationVirialOfAVelocityChange) {
  // The stress of the midpoint step applies ResistanceMatrix::lubrication_virial to velocity
  // changes; on a dense sheared state it must equal the change of the force pass's lubrication
  // virial between two velocity fields, Lees-Edwards images included, to rounding.
  Scene s = thicken::testing::bare_scene();
  s.flow.rate = 2.0;
  s.lubrication.enabled = true;
  s.drag.eta0 = 1.0;
  Simulation sim(s, thicken::testing::jittered_lattice(7, 0.55, 0.12, 3));
  Particles p = sim.particles();
  PairList list = sim.pairs();
  Box box = sim.box();
  box.set_strain(0.37);
  PairForces pf(sim.physics(), 1);
  std::mt19937_64 rng(5);
  std::normal_distribution<double> g;
  Stress virial[2];
  Eigen::VectorXd du(6 * p.size());
  for (int k = 0; k < 2; ++k) {
    for (std::size_t i = 0; i < p.size(); ++i) {
      double u[6];
      for (double& x : u) x = g(rng);
      p.vx[i] = u[0], p.vy[i] = u[1], p.vz[i] = u[2], p.wx[i] = u[3], p.wy[i] = u[4], p.wz[i] = u[5];
      for (int c = 0; c < 6; ++c) du[6 * i + c] = k == 0 ? u[c] : du[6 * i + c] - u[c];
    }
    virial[k] = pf.compute(p, box, list, 0, 0.0, true).virial.term[LUBRICATION];
  }
  ResistanceMatrix r(sim.physics());
  r.assemble(p, box, list, 0.0, 0.0, 1.0);
  const Stress change = r.lubrication_virial(list, du.data());
  double scale = 0;
  for (int c = 0; c < 6; ++c) scale = std::max(scale, std::abs(change[c]));
  EXPECT_GT(scale, 100.0);  // near-contact pairs are in the state
  for (int c = 0; c < 6; ++c) EXPECT_NEAR(change[c], virial[0][c] - virial[1][c], 1e-11 * scale) << c;
}

TEST(OverdampedStress, BrownianDriftGivesTheViscosityOfInertialDynamics) {
  // Independent runs (own seeds and packings): their difference has the combined blocking error
  // sigma = sqrt(e_v^2 + e_o^2), and 3 sigma is the tolerance. Verlet's stress is white noise of
  // the thermal velocities (0.18 / sqrt(strain) in eta_r), the overdamped one's the slower
  // structural fluctuations (0.12 / sqrt(strain)): these strains make sigma ~ 0.04 against a drift
  // of 0.27 (measured: 1.3 sigma apart with it, 7.8 sigma without; docs/numerics.md).
  const OneThread one;
  const Viscosity v = measure("verlet", 2, 41.0, 1);
  const Viscosity o = measure("overdamped", 1, 16.0, 8);
  const double sigma = std::hypot(v.error, o.error);
  const std::string numbers = "verlet " + std::to_string(v.mean) + " +- " + std::to_string(v.error) + ", overdamped " +
                              std::to_string(o.mean) + " +- " + std::to_string(o.error) + " of which the drift " +
                              std::to_string(o.brownian);
  std::printf("%s; sigma %.4f\n", numbers.c_str(), sigma);
  EXPECT_NEAR(o.mean, v.mean, 3 * sigma) << numbers;
  // The check sees the drift: the overdamped stress without it (its Brownian term is the drift
  // alone) would fail it.
  EXPECT_GT(std::abs(o.mean - o.brownian - v.mean), 3 * sigma) << numbers;
}

TEST(OverdampedStress, EvaluatingTheStressLeavesTheTrajectoryAlone) {
  // The stress of a midpoint step takes its own solves and passes, and must not perturb the step:
  // the same run with a stress every step and with none ends on the same bits.
  const OneThread one;
  std::vector<double> end[2];
  for (int want = 0; want < 2; ++want) {
    Scene s = brownian_scene("overdamped");
    Simulation sim(s, thicken::testing::packed(100, 0.35, 1));
    StressByTerm acc;
    for (int k = 0; k < 200; ++k) sim.step(want == 1, &acc);
    sim.state_in_tag_order(end[want], 0);
    if (want) {
      EXPECT_NE(acc.term[BROWNIAN][XZ], 0.0);
    }
  }
  EXPECT_EQ(end[0], end[1]);
}
