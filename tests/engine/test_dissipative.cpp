// The implicit and overdamped integrators: the resistance matrix against the force pass it
// linearises, and the physics they share with explicit Verlet (model.md §10 items 3-5).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "engine/errors.hpp"
#include "engine/pair_forces.hpp"
#include "engine/resistance.hpp"
#include "helpers.hpp"

using namespace thicken;
using namespace thicken::testing;

namespace {

// 6N velocities (v, w) per particle in storage order.
std::vector<double> random_velocities(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g;
  std::vector<double> v(6 * n);
  for (auto& x : v) x = g(rng);
  return v;
}

void set_velocities(Particles& p, const std::vector<double>& v) {
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.vx[i] = v[6 * i], p.vy[i] = v[6 * i + 1], p.vz[i] = v[6 * i + 2];
    p.wx[i] = v[6 * i + 3], p.wy[i] = v[6 * i + 4], p.wz[i] = v[6 * i + 5];
  }
}

std::vector<double> forces(const Particles& p) {
  std::vector<double> f(6 * p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    f[6 * i] = p.fx[i], f[6 * i + 1] = p.fy[i], f[6 * i + 2] = p.fz[i];
    f[6 * i + 3] = p.tx[i], f[6 * i + 4] = p.ty[i], f[6 * i + 5] = p.tz[i];
  }
  return f;
}

// Time for two spheres pushed together by +-F to close from h0 to h under drag and squeeze
// lubrication, overdamped (model.md §10 item 3): dh/dt = -2F / (zeta + 2C(h)), C = (3 pi/2) a^2 /
// (h + delta a) for eta0 = 1.
double squeeze_time(double h0, double h, double F) {
  const double zeta = 3 * M_PI, c = 1.5 * M_PI * 0.25, da = 5e-4;
  return (zeta * (h0 - h) + 2 * c * std::log((h0 + da) / (h + da))) / (2 * F);
}

// A free Brownian gas (drag and its noise only, eta0 = kT = 1) stepped by `type` with time step dt.
Scene brownian_gas(const char* type, double dt) {
  Scene s = bare_scene();
  s.drag.eta0 = 1.0;
  s.thermal.kT = 1.0;
  s.integrator.type = type;
  s.integrator.dt = dt;
  return s;
}

}  // namespace

TEST(Resistance, IsTheExactJacobianOfTheLubricationForces) {
  // On a dense sheared state, F_lub(V1) - F_lub(V2) = -R (V1 - V2) for any two velocity fields,
  // with the image jumps across the Lees-Edwards boundary cancelling.
  Scene s = bare_scene();
  s.flow.rate = 2.0;
  s.lubrication.enabled = true;
  s.drag.eta0 = 1.0;
  Simulation sim(s, jittered_lattice(7, 0.55, 0.12, 3));
  Particles p = sim.particles();
  PairList list = sim.pairs();
  Box box = sim.box();
  box.set_strain(0.37);
  PairForces pf(sim.physics(), 1);
  const auto v1 = random_velocities(p.size(), 1), v2 = random_velocities(p.size(), 2);
  set_velocities(p, v1);
  pf.compute(p, box, list, 0, 0.0, false);
  const auto f1 = forces(p);
  set_velocities(p, v2);
  pf.compute(p, box, list, 0, 0.0, false);
  const auto f2 = forces(p);

  ResistanceMatrix r(sim.physics());
  r.assemble(p, box, list, 0.0, 0.0, 1.0);
  Eigen::VectorXd dv(6 * p.size());
  for (Eigen::Index k = 0; k < dv.size(); ++k) dv[k] = v1[k] - v2[k];
  const Eigen::VectorXd rdv = r.matrix() * dv;
  double worst = 0, scale = 0;
  for (Eigen::Index k = 0; k < dv.size(); ++k) {
    worst = std::max(worst, std::abs(f1[k] - f2[k] + rdv[k]));
    scale = std::max(scale, std::abs(rdv[k]));
  }
  EXPECT_GT(scale, 100.0);  // near-contact pairs are in the state
  EXPECT_LT(worst, 1e-11 * scale);

  // Symmetric, and positive semi-definite (the dissipation of any field is >= 0).
  const SparseRowMatrix& m = r.matrix();
  EXPECT_LT((SparseRowMatrix(m.transpose()) - m).norm(), 1e-12 * m.norm());
  for (std::uint64_t seed = 3; seed < 8; ++seed) {
    const auto v = random_velocities(p.size(), seed);
    const Eigen::Map<const Eigen::VectorXd> x(v.data(), v.size());
    EXPECT_GE(x.dot(m * x), 0.0);
  }
}

TEST(Overdamped, SphereMovesAtTerminalVelocityAndJoinsTheFlow) {
  // No inertia: under F the velocity is F / (3 pi eta0) from the first step; a free sphere in shear
  // moves with u = rate z x_hat and spins at rate/2 (model.md §10 items 4 and 6).
  Scene s = bare_scene();
  s.drag.eta0 = 2.0;
  s.flow.rate = 1.5;
  s.integrator.type = "overdamped";
  s.integrator.dt = 1e-3;
  const double a[3] = {1, 2, 3}, b[3] = {4, 5, 1};
  Simulation sim(s, two_particles(8, a, b));
  sim.set_external_force(0, 1.0, 0.0, -2.0);
  sim.step(false);
  std::vector<double> v, w;
  sim.state_in_tag_order(v, 1);
  sim.state_in_tag_order(w, 2);
  const double zeta = 3 * M_PI * 2.0;
  EXPECT_NEAR(v[0], 1.5 * 3.0 + 1.0 / zeta, 1e-12);
  EXPECT_NEAR(v[2], -2.0 / zeta, 1e-12);
  EXPECT_NEAR(v[3], 1.5 * 1.0, 1e-12);
  EXPECT_NEAR(v[5], 0.0, 1e-12);
  EXPECT_NEAR(w[1], 0.75, 1e-12);
  EXPECT_NEAR(w[4], 0.75, 1e-12);
}

TEST(Implicit, DragRelaxationIsBackwardEulerOfTheExponential) {
  // m dv/dt = -zeta v with theta = 1: v_n = v0 / (1 + zeta dt/m)^n, which tends to exp(-zeta t/m).
  Scene s = bare_scene();
  s.drag.eta0 = 1.0;
  s.integrator.type = "implicit";
  s.integrator.dt = 1e-4;
  InitialState st = cubic_lattice(1, 6.0);
  st.vx = {1.0}, st.vy = {0.0}, st.vz = {0.0}, st.wx = {0.0}, st.wy = {2.0}, st.wz = {0.0};
  Simulation sim(s, st);
  const int steps = 1061;
  for (int k = 0; k < steps; ++k) sim.step(false);
  const double c = 3 * M_PI * 1e-4, cr = M_PI * 1e-4 / 0.1;
  EXPECT_NEAR(sim.particles().vx[0], std::pow(1 + c, -steps), 1e-10);
  EXPECT_NEAR(sim.particles().wy[0], 2.0 * std::pow(1 + cr, -steps), 1e-10);
  EXPECT_NEAR(sim.particles().vx[0], std::exp(-3 * M_PI * steps * 1e-4), 2e-4);
}

TEST(Implicit, ThermalGasKeepsEquipartitionAtLargeSteps) {
  // With zeta dt / m = 0.19 backward Euler alone would cool the gas by 9 %; the noise amplitude
  // carries the correction, so <m v_a^2> = <I w_a^2> = kT.
  Simulation sim(brownian_gas("implicit", 0.02), cubic_lattice(6, 3.0));
  double sv = 0, sw = 0;
  int samples = 0;
  for (int k = 0; k < 6000; ++k) {
    sim.step(false);
    if (k < 200 || k % 5) continue;
    const Particles& p = sim.particles();
    for (std::size_t i = 0; i < p.size(); ++i) {
      sv += p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i] + p.vz[i] * p.vz[i];
      sw += 0.1 * (p.wx[i] * p.wx[i] + p.wy[i] * p.wy[i] + p.wz[i] * p.wz[i]);
    }
    ++samples;
  }
  const double dof = 3.0 * samples * 216;
  // 1160 samples 5 steps apart of 648 components. Backward Euler keeps a fraction 1/(1 + zeta dt/m)
  // = 0.84 of v per step (w: 1/(1 + zeta_r dt/I) = 0.61), so successive samples of v^2 correlate by
  // rho = 0.84^10 = 0.18 (w^2: 0.0076): 7.5e5 (1 - rho)/(1 + rho) = 5.3e5 (7.4e5) independent draws
  // of variance at most 2 (kT)^2 (Gaussian; less for uniform noise): sigma = 0.0020 (0.0016). The
  // bands are 3.5 sigma.
  EXPECT_NEAR(sv / dof, 1.0, 0.0068);
  EXPECT_NEAR(sw / dof, 1.0, 0.0058);
}

TEST(Overdamped, BrownianGasDiffusesWithStokesEinsteinD) {
  // MSD = 6 D t with D = kT / zeta = 0.10610 (model.md §10 item 5), exact for Euler-Maruyama.
  const InitialState st = cubic_lattice(10, 3.0);
  Simulation sim(brownian_gas("overdamped", 0.01), st);
  const int steps = 200;
  // Unwrapped displacement from the per-step velocities (no shear: no LE shifts).
  std::vector<double> disp(3 * st.x.size(), 0.0), v;
  for (int k = 0; k < steps; ++k) {
    sim.step(false);
    sim.state_in_tag_order(v, 1);
    for (std::size_t q = 0; q < v.size(); ++q) disp[q] += 0.01 * v[q];
  }
  double msd = 0;
  for (double d : disp) msd += d * d;
  msd /= st.x.size();
  const double expect = 6 * (1.0 / (3 * M_PI)) * steps * 0.01;
  // 3000 independent Gaussian components: one sigma of their mean square is sqrt(2/3000) = 2.6 %;
  // the band is 3.5 sigma.
  EXPECT_NEAR(msd / expect, 1.0, 3.5 * std::sqrt(2.0 / 3000));
}

TEST(Squeeze, TwoSpheresCloseAsTheOverdampedLawWithEachIntegrator) {
  // model.md §10 item 3: h from 0.1 to 0.01 takes t = [zeta (h0 - h) + 2 C0 ln((h0 + da)/(h + da))]
  // / 2F = 3.0852 for F = 1, eta0 = 1, and the same for F = eta0 = 10. At eta0 = 10 the inertial
  // time m / (zeta + 2C) < 3e-3 << t, so the implicit integrator and explicit Verlet must give it too.
  const double t_expect = squeeze_time(0.1, 0.01, 1.0);
  EXPECT_NEAR(t_expect, 3.0852, 1e-4);
  for (const char* type : {"overdamped", "implicit", "verlet"}) {
    Scene s = bare_scene();
    s.drag.eta0 = 10.0;
    s.lubrication.enabled = true;
    s.lubrication.log_terms = false;  // the squeeze mode alone, as in the closed form
    s.integrator.type = type;
    // Verlet evaluates lubrication with the half-step velocities, an O(dt) error in this closing
    // law (0.9 % at dt = 2e-4, 0.17 % at 2e-5); the implicit solve has no such lag.
    const bool verlet = std::string(type) == "verlet";
    const double dt = verlet ? 2e-5 : 2e-4;
    s.integrator.dt = dt;
    const double a[3] = {2.0, 3.0, 3.0}, b[3] = {3.1, 3.0, 3.0};
    InitialState st = two_particles(6.5, a, b);
    // The inertial engines start at the overdamped closing speed, so no start-up transient remains.
    const double v0 = 1.0 / (3 * M_PI + 2 * 1.5 * M_PI * 0.25 / (0.1 + 5e-4));  // F / eta0 = 1
    st.vx = {v0, -v0}, st.vy = {0, 0}, st.vz = {0, 0};
    Simulation sim(s, st);
    sim.set_external_force(0, 10.0, 0, 0);
    sim.set_external_force(1, -10.0, 0, 0);
    auto gap = [&] {
      std::vector<double> x;
      sim.state_in_tag_order(x, 0);
      return x[3] - x[0] - 1.0;
    };
    double t_cross = -1, h_prev = gap();
    for (int k = 0; k < 400000 && t_cross < 0; ++k) {
      sim.step(false);
      const double h = gap();
      if (h <= 0.01) t_cross = sim.time() - dt * (0.01 - h) / (h_prev - h);
      h_prev = h;
    }
    EXPECT_NEAR(t_cross, t_expect, (verlet ? 2.5e-3 : 1e-3) * t_expect) << type;
  }
}

TEST(Solvers, ConjugateGradientAndSparseCholeskyAgreeOnADenseShearedState) {
  // One implicit and one overdamped step from the same dense state, every term on, athermal: CG at
  // a tolerance of 1e-12 and LDLT must give the same velocities.
  for (const char* type : {"implicit", "overdamped"}) {
    std::vector<double> v[2];
    for (int k = 0; k < 2; ++k) {
      Scene s;
      s.flow.rate = 2.0;
      s.contact.k0 = 1e4;
      s.thermal.kT = 0.0;
      s.integrator.type = type;
      s.integrator.dt = 1e-4;
      s.integrator.solver = k == 0 ? "cg" : "ldlt";
      s.integrator.tolerance = 1e-12;
      Simulation sim(s, jittered_lattice(6, 0.56, 0.1, 5));
      for (int n = 0; n < 3; ++n) sim.step(false);
      sim.state_in_tag_order(v[k], 1);
    }
    double worst = 0, scale = 0;
    for (std::size_t q = 0; q < v[0].size(); ++q) {
      worst = std::max(worst, std::abs(v[0][q] - v[1][q]));
      scale = std::max(scale, std::abs(v[1][q]));
    }
    EXPECT_GT(scale, 1.0) << type;
    EXPECT_LT(worst, 1e-9 * scale) << type;
  }
}

TEST(Overdamped, MidpointSchemeSamplesTheBoltzmannPairDistributionNearContact) {
  // Brownian spheres with lubrication and soft contacts (no friction), no shear: the equilibrium
  // is uniform in configuration space times exp(-U_contact / kT). The mobility of a pair's normal
  // mode vanishes as h -> 0, so without the drift kT div(R^-1) (which the midpoint scheme supplies)
  // pairs pile up near contact: one Euler-Maruyama solve per step gives 1.27 (measured) for the ratio
  // below instead of
  //   [V(1 < r < 1.05) + sqrt(pi kT / 2k)] / V(1.05 < r < 1.25) = (0.0525 + 0.0125) / 0.265 = 0.245
  // (shell volumes over 4 pi, the overlap layer weighted by the Boltzmann factor of the contact).
  Scene s = bare_scene();
  s.drag.eta0 = 1.0;
  s.lubrication.enabled = true;
  s.contact.enabled = true;
  s.contact.k = 1e4;
  s.contact.mu = 0.0;
  s.thermal.kT = 1.0;
  s.thermal.lubrication_noise = true;
  s.integrator.type = "overdamped";
  s.integrator.dt = 2e-4;
  Simulation sim(s, cubic_lattice(3, 2.0));  // 27 spheres in a box of 6: 351 pairs
  double near = 0, far = 0;
  for (int k = 0; k < 150000; ++k) {
    sim.step(false);
    if (k < 5000 || k % 4) continue;
    const Particles& p = sim.particles();
    for (std::size_t i = 0; i < p.size(); ++i)
      for (std::size_t j = i + 1; j < p.size(); ++j) {
        double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i], dz = p.z[j] - p.z[i];
        sim.box().minimum_image(dx, dy, dz);
        const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
        if (r < 1.05)
          near += 1;
        else if (r < 1.25)
          far += 1;
      }
  }
  ASSERT_GT(far, 1000);
  const double ratio = near / far;
  std::printf("near / far = %.4f\n", ratio);
  // 27 spheres in a box of 6: to first order in the density of the 25 others, (N - 2)/V = 0.116,
  // the pair distribution is g(r) = 1 + 0.116 V_ov(r), V_ov(r) = (pi/12)(4 + r)(2 - r)^2 the
  // overlap of the two spheres of exclusion, which raises the ratio from 0.2447 to 0.2522
  // (quadrature of the shells above; the second order is a few 1e-3).
  // Statistical error: the same run 17 times longer gave 0.2489 +- 0.0058 (jackknife over 20 blocks
  // of t = 25), so this one has sigma = 0.0058 sqrt(17.2) = 0.024; blocks of t = 1.5 within this
  // run give half of that: the shells' occupancy stays correlated longer. The band is 3.5 sigma =
  // 0.084; the Euler-Maruyama value 1.27 is 40 sigma away.
  EXPECT_NEAR(ratio, 0.2522, 3.5 * 0.024) << near << " near, " << far << " far";
}
