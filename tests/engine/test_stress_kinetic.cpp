// The kinetic stress -(1/V) sum_i m v' (x) v' (model.md §3, with v' = v - rate z x_hat the velocity
// relative to the imposed flow) of a thermal ideal gas under shear, against the stationary
// covariance of the Langevin velocity relative to the flow.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "helpers.hpp"

using namespace thicken;
using namespace thicken::testing;

TEST(KineticStress, ShearedIdealGasHasTheLangevinCovariance) {
  // Free spheres with drag towards u(z) = rate z x_hat and its noise. Relative to the local flow,
  // dv'_x = -g v'_x dt - rate v'_z dt + noise (the flow seen by a particle changes as it moves in
  // z), dv'_y,z = -g v'_y,z dt + noise, with g = zeta / m = 3 pi eta0. The stationary covariance C
  // solves A C + C A^T = 2 g kT/m I with A = [[g, 0, rate], [0, g, 0], [0, 0, g]]:
  //   C_yy = C_zz = kT/m,  C_xz = -rate kT / (2 g m),  C_xx = kT/m (1 + rate^2 / (2 g^2)),
  // so sigma_xx = -n kT (1 + rate^2 / (2 g^2)), sigma_yy = sigma_zz = -n kT, sigma_xz = +n kT rate /
  // (2 g) > 0 (model.md §3: the kinetic term adds to the shear stress), sigma_xy = sigma_yz = 0.
  // BAOAB at step dt maps v' at the step's start to c S^2 v' + S G (S: a half drift, which shifts
  // v'_x by -b v'_z with b = rate dt/2; the O step: c = exp(-g dt), G of variance (1 - c^2) kT/m),
  // whose stationary covariance is exactly C_zz = kT/m,
  //   C_xz = -b (1 + c^2)/(1 - c^2) kT/m,  C_xx = kT/m (1 + b^2 + 8 b^2 c^2 / (1 - c^2)^2),
  // the values above to O((g dt)^2): 0.4 % and 0.02 % from them at g dt = 0.094.
  const double rate = 4.0, kT = 1.0, g = 3 * M_PI, dt = 0.01;
  Scene s = bare_scene();
  s.flow.rate = rate;
  s.drag.eta0 = 1.0;
  s.thermal.kT = kT;
  s.integrator.dt = dt;
  s.system.seed = 11;
  const InitialState st = jittered_lattice(8, 0.05, 0.0, 1);  // 512 dilute spheres, no interactions
  Simulation sim(s, st);
  const double N = 512, V = st.L[0] * st.L[1] * st.L[2], n = N / V;
  for (int k = 0; k < 100; ++k) sim.step(false);  // t = 1 = 9.4 m/zeta from the affine start

  // Samples every 25 steps (t = 0.25 = 2.4 m/zeta): products of velocities decorrelate as
  // exp(-2 g t) = 0.009, and the shear-coupled terms (rate t)^2 exp(-2 g t) likewise, so the M
  // samples of N particles are N M independent draws to within 2 %.
  const int M = 400, every = 25;
  std::vector<Stress> samples;
  for (int k = 0; k < M * every; ++k) {
    const bool want = k % every == 0;
    StressByTerm one;
    sim.step(want, &one);
    if (want) samples.push_back(one.term[KINETIC]);
  }
  Stress mean{};
  for (const Stress& x : samples)
    for (int c = 0; c < 6; ++c) mean[c] += x[c] / M;

  const double c = std::exp(-g * dt), b = rate * dt / 2, c2 = c * c;
  const double cxx = kT * (1 + b * b + 8 * b * b * c2 / ((1 - c2) * (1 - c2))), cyy = kT, czz = kT;
  const double cxz = -b * (1 + c2) / (1 - c2) * kT;
  EXPECT_NEAR(cxz / (-rate * kT / (2 * g)), 1.0, 5e-3);  // the continuous limit
  EXPECT_NEAR(cxx / (kT * (1 + rate * rate / (2 * g * g))), 1.0, 5e-4);
  const Stress expect = {-n * cxx, -n * cyy, -n * czz, 0.0, -n * cxz, 0.0};
  // Per particle, for Gaussian velocities: Var(v_a v_b) = C_aa C_bb + C_ab^2 (Isserlis), so the
  // mean over N M draws has sigma_ab = n sqrt((C_aa C_bb + C_ab^2) / (N M)); the band is 3.5 sigma.
  const double var[6] = {2 * cxx * cxx, 2 * cyy * cyy, 2 * czz * czz, cxx * cyy, cxx * czz + cxz * cxz, cyy * czz};
  for (int c = 0; c < 6; ++c) {
    const double sigma = n * std::sqrt(var[c] / (N * M));
    std::printf("sigma_%.2s = %.6f, expected %.6f, off by %.2f sigma\n", kComponentNames + 3 * c, mean[c], expect[c],
                (mean[c] - expect[c]) / sigma);
    EXPECT_NEAR(mean[c], expect[c], 3.5 * sigma)
        << "component " << c << " (" << kComponentNames << "), sigma " << sigma;
  }
  // The band resolves the shear parts: rate/(2g) in sigma_xz is 90 sigma, the 9 % excess of
  // sigma_xx 26 sigma.
  EXPECT_GT(-n * cxz, 20 * n * std::sqrt(var[XZ] / (N * M)));
  EXPECT_GT(n * (cxx - kT), 20 * n * std::sqrt(var[XX] / (N * M)));
}
