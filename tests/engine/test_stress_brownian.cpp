// The Brownian (pair-noise) stress of one lubricated pair held fixed: zero mean, and the variance
// per component that the fluctuation-dissipation amplitudes sqrt(2 kT A / dt) of the squeeze and
// shear modes give it (model.md §1.5, §3). The same numbers check the noise amplitude mode by mode.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "engine/pair_forces.hpp"
#include "engine/pair_list.hpp"
#include "helpers.hpp"

using namespace thicken;
using namespace thicken::testing;

namespace {

void check_pair_noise_virial(const char* noise) {
  // Pair along n = (0.6, 0, 0.8) at gap h = 0.03, at rest: the lubrication forces vanish and the
  // pair virial V sigma = r sym(n (x) B) is the noise's alone. B = b_n n + b_1 t1 + b_2 y_hat with
  // t1 = (nz, 0, -nx), and b_n, b_1, b_2 independent with variances s_n^2 = 2 kT A_sq / dt and
  // s_t^2 = 2 kT A_sh / dt (A_sq = 6 pi eta0 (a/4)/(xi + delta), A_sh = 6 pi eta0 (a/6) log(1/(xi + delta))):
  //   V sigma_xx = r nx (b_n nx + b_1 nz)         Var = r^2 nx^2 (nx^2 s_n^2 + nz^2 s_t^2)
  //   V sigma_zz = r nz (b_n nz - b_1 nx)         Var = r^2 nz^2 (nz^2 s_n^2 + nx^2 s_t^2)
  //   V sigma_xz = r (2 b_n nx nz + b_1 (nz^2 - nx^2)) / 2
  //                                               Var = r^2 (4 nx^2 nz^2 s_n^2 + (nz^2 - nx^2)^2 s_t^2) / 4
  //   V sigma_xy = r nx b_2 / 2, V sigma_yz = r nz b_2 / 2, V sigma_yy = 0.
  const double nx = 0.6, nz = 0.8, h = 0.03, r = 1 + h, eta0 = 1.3, kT = 0.7, dt = 2e-5;
  Scene s = bare_scene();
  s.lubrication.enabled = true;
  s.drag.eta0 = eta0;
  s.thermal.kT = kT;
  s.thermal.lubrication_noise = true;
  s.thermal.noise = noise;
  s.integrator.dt = dt;
  const Physics ph = make_physics(s);
  Particles p;
  p.resize(2);
  p.x = {3.0, 3.0 + r * nx}, p.y = {4.0, 4.0}, p.z = {3.0, 3.0 + r * nz};
  Box box;
  box.set_lengths(8.0, 8.0, 8.0);
  PairList list;
  PairListBuilder(true).rebuild(p, box, ph.cutoff + ph.skin, 0.0, list);
  ASSERT_EQ(list.pairs(), 1u);
  // The list may hold the pair either way round; the virial is the same (dr and F_i both flip).
  PairForces forces(ph, 5);

  const double xi = h / 0.5 + 1e-3;
  const double a_sq = 6 * M_PI * eta0 * 0.125 / xi, a_sh = 6 * M_PI * eta0 * (0.5 / 6) * std::log(1 / xi);
  const double sn2 = 2 * kT * a_sq / dt, st2 = 2 * kT * a_sh / dt;
  const double var[6] = {r * r * nx * nx * (nx * nx * sn2 + nz * nz * st2),
                         0.0,
                         r * r * nz * nz * (nz * nz * sn2 + nx * nx * st2),
                         r * r * nx * nx * st2 / 4,
                         r * r * (4 * nx * nx * nz * nz * sn2 + std::pow(nz * nz - nx * nx, 2) * st2) / 4,
                         r * r * nz * nz * st2 / 4};

  const int M = 20000;  // independent draws: the pair noise of every step has its own counter
  double sum[6] = {}, sum2[6] = {}, sum4[6] = {};
  for (int step = 1; step <= M; ++step) {
    const PairForceResult res = forces.compute(p, box, list, step, 0.0, true);
    for (int c = 0; c < 6; ++c) {
      const double v = res.virial.term[BROWNIAN][c];
      sum[c] += v, sum2[c] += v * v, sum4[c] += v * v * v * v;
      ASSERT_NEAR(res.virial.term[LUBRICATION][c], 0.0, 1e-12 * std::sqrt(sn2)) << "at rest";
    }
  }
  EXPECT_EQ(sum2[YY], 0.0);
  for (int c : {XX, ZZ, XY, XZ, YZ}) {
    const double m2 = sum2[c] / M, m4 = sum4[c] / M;
    // Mean: zero within 3.5 sigma, sigma = sqrt(Var / M).
    EXPECT_NEAR(sum[c] / M, 0.0, 3.5 * std::sqrt(var[c] / M)) << noise << " component " << c;
    // Second moment: its own standard error from the fourth moment, sqrt((<x^4> - <x^2>^2) / M),
    // about 0.6 % (uniform) to 1 % (Gaussian) of Var; the band is 3.5 of those. A 5 % error in a
    // mode's amplitude moves Var by 10 %, 10 to 16 of them.
    const double err = std::sqrt((m4 - m2 * m2) / M);
    EXPECT_NEAR(m2, var[c], 3.5 * err) << noise << " component " << c << ": " << m2 / var[c] << " of the FDT variance";
    EXPECT_LT(err, 0.012 * var[c]);
  }
}

}  // namespace

TEST(BrownianStress, PairNoiseVirialHasTheFdtVarianceUniform) { check_pair_noise_virial("uniform"); }
TEST(BrownianStress, PairNoiseVirialHasTheFdtVarianceGaussian) { check_pair_noise_virial("gaussian"); }
