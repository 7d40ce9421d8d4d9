// The lubrication stress of one pair carried by the imposed shear, against the stresslet worked out
// by hand from model.md §1.1 (squeeze and shear modes) and §3 (sigma = (1/V) sym(dr (x) F_i), dr =
// x_j - x_i, F_i the force on i); and eta_r = sigma_xz / (eta0 rate) of that pair.
#include <gtest/gtest.h>

#include <cmath>

#include "helpers.hpp"

using namespace thicken;
using namespace thicken::testing;

namespace {

constexpr double kRate = 2.5, kEta0 = 1.7, kL = 8.0, kA = 0.5, kDelta = 1e-3;

// A pair in the x-z plane along n = (nx, 0, nz) at centre distance r, both spheres on the imposed
// flow: v = rate z x_hat, w = Omega = (0, rate/2, 0) (what Simulation gives a state without velocities).
//   dv = rate r nz x_hat;  du = dv - a (w_i + w_j) x n = dv - a rate (y_hat x n) = rate (nz (r - a), 0, a nx)
//   normal:      vn = du . n = rate r nx nz
//   tangential:  du_t = du - vn n = rate (r nz^2 - a) t,  t = (nz, 0, -nx)
//   F_i = A_sq vn n + A_sh du_t,  A_sq = 6 pi eta0 (a/4) / (xi + delta),  A_sh = 6 pi eta0 (a/6) log(1/(xi + delta))
//   with xi = max(r - 1, 0) / a, and V sigma = r sym(n (x) F_i):
//   V sigma_xx = r (A_sq vn nx^2 + A_sh ut nx nz)
//   V sigma_zz = r (A_sq vn nz^2 - A_sh ut nx nz)
//   V sigma_xz = r (A_sq vn nx nz + A_sh ut (nz^2 - nx^2) / 2),  ut = rate (r nz^2 - a)
// and sigma_yy = sigma_xy = sigma_yz = 0.
Stress expected_lubrication_stress(double nx, double nz, double r) {
  const double xi = std::max(r - 2 * kA, 0.0) / kA + kDelta;
  const double a_sq = 6 * M_PI * kEta0 * (kA / 4) / xi, a_sh = 6 * M_PI * kEta0 * (kA / 6) * std::log(1 / xi);
  const double vn = kRate * r * nx * nz, ut = kRate * (r * nz * nz - kA);
  const double V = kL * kL * kL;
  Stress s{};
  s[XX] = r * (a_sq * vn * nx * nx + a_sh * ut * nx * nz) / V;
  s[ZZ] = r * (a_sq * vn * nz * nz - a_sh * ut * nx * nz) / V;
  s[XZ] = r * (a_sq * vn * nx * nz + a_sh * ut * (nz * nz - nx * nx) / 2) / V;
  return s;
}

Scene lubricated_shear() {
  Scene s = bare_scene();
  s.flow.rate = kRate;
  s.drag.eta0 = kEta0;
  s.lubrication.enabled = true;
  s.contact.enabled = true;  // k = k0 rate; only pairs with r < d touch
  s.contact.mu = 0.0;
  return s;
}

// The stress of the pair, i at (3, 4, zi) and j at i + r n; across = j beyond the top (or the
// bottom) of the box, so that the box wraps it with the LE offset of strain 0.37 and the pair
// meets through the boundary (its relative velocity then carries the jump rate Lz).
StressByTerm pair_stress(double nx, double nz, double r, bool across) {
  const double zi = across ? (nz > 0 ? kL - 0.3 : 0.3) : 3.0;
  const double xi[3] = {3.0, 4.0, zi}, xj[3] = {3.0 + r * nx, 4.0, zi + r * nz};
  InitialState st = two_particles(kL, xi, xj);
  st.strain = across ? 0.37 : 0.0;
  Simulation sim(lubricated_shear(), st);
  StressByTerm out;
  sim.refresh(true, &out);
  return out;
}

}  // namespace

TEST(LubricationStress, PairOnTheShearFlowGivesTheHandStresslet) {
  // Three orientations: (0.6, 0.8) has both modes; on the compression axis (1, -1)/sqrt 2 the
  // squeeze mode dominates (ut = rate h/2); along the extension axis the pair separates.
  const double s2 = 1 / std::sqrt(2.0);
  const double dirs[][2] = {{0.6, 0.8}, {s2, -s2}, {-0.8, 0.6}, {s2, s2}};
  for (const auto& d : dirs)
    for (double r : {1.02, 1.1})
      for (bool across : {false, true}) {
        const StressByTerm s = pair_stress(d[0], d[1], r, across);
        const Stress e = expected_lubrication_stress(d[0], d[1], r);
        const double scale = std::abs(e[XX]) + std::abs(e[XZ]) + std::abs(e[ZZ]);
        const auto& lub = s.term[LUBRICATION];
        for (int c = 0; c < 6; ++c)
          EXPECT_NEAR(lub[c], e[c], 1e-12 * scale)
              << "n = (" << d[0] << ", 0, " << d[1] << "), r = " << r << ", across " << across << ", component " << c;
        // Nothing else: no contact, no noise, and the particles sit on the flow (no kinetic part).
        for (int t : {CONTACT, FRICTION, BROWNIAN, KINETIC})
          for (int c = 0; c < 6; ++c) EXPECT_EQ(s.term[t][c], 0.0) << "term " << kTermNames[t];
        // Lubrication only dissipates: its shear stress is positive for every orientation.
        EXPECT_GT(lub[XZ], 0.0);
      }
}

TEST(LubricationStress, InContactTheCoefficientsSitAtZeroGap) {
  // Overlapping by 0.5 %: lubrication at xi = 0 (X = 1/delta, L = log(1/delta)), the contact term
  // beside it is -(1/V) k delta r n (x) n.
  const double nx = 0.6, nz = 0.8, r = 0.995;
  const StressByTerm s = pair_stress(nx, nz, r, false);
  const Stress e = expected_lubrication_stress(nx, nz, r);
  for (int c = 0; c < 6; ++c) EXPECT_NEAR(s.term[LUBRICATION][c], e[c], 1e-12 * std::abs(e[XX]));
  const double k = 1e7 * kRate, V = kL * kL * kL;
  EXPECT_NEAR(s.term[CONTACT][XZ], -k * (1 - r) * r * nx * nz / V, 1e-12 * k / V);
  EXPECT_NEAR(s.term[CONTACT][XX], -k * (1 - r) * r * nx * nx / V, 1e-12 * k / V);
}

TEST(LubricationStress, PairAlongTheVorticityFeelsNoFlow) {
  // n = y_hat: dv = 0 and (w_i + w_j) x n = 0, so no lubrication force and no stress.
  Scene s = lubricated_shear();
  const double xi[3] = {3.0, 3.0, 3.0}, xj[3] = {3.0, 4.05, 3.0};
  Simulation sim(s, two_particles(kL, xi, xj));
  StressByTerm out;
  sim.refresh(true, &out);
  for (double c : out.term[LUBRICATION]) EXPECT_NEAR(c, 0.0, 1e-15);
}

TEST(LubricationStress, RelativeViscosityOfThePair) {
  // eta_r = sigma_xz / (eta0 rate), without the solvent's 1 (conventions.md), as the run reports
  // it (Physics::eta_r of the total stress). For n = (0.6, 0, 0.8), r = 1.02 in V = 512:
  // xi + delta = 0.041, A_sq = 6 pi 1.7 / 8 / 0.041, A_sh = 6 pi 1.7 / 12 log(1/0.041),
  // vn = 2.5 * 1.02 * 0.48, ut = 2.5 (1.02 * 0.64 - 0.5), so
  // eta_r = 1.02 (A_sq vn 0.48 + A_sh ut 0.14) / (512 * 1.7 * 2.5).
  const double xi = 0.041, a_sq = 6 * M_PI * 1.7 / 8 / xi, a_sh = 6 * M_PI * 1.7 / 12 * std::log(1 / xi);
  const double vn = 2.5 * 1.02 * 0.48, ut = 2.5 * (1.02 * 0.64 - 0.5);
  const double expect = 1.02 * (a_sq * vn * 0.48 + a_sh * ut * 0.14) / (512 * 1.7 * 2.5);
  EXPECT_NEAR(expect, 0.0271193, 1e-7);  // the number itself, so a change of the formula shows
  Scene sc = lubricated_shear();
  const double pi[3] = {3.0, 4.0, 3.0}, pj[3] = {3.0 + 1.02 * 0.6, 4.0, 3.0 + 1.02 * 0.8};
  Simulation sim(sc, two_particles(kL, pi, pj));
  StressByTerm out;
  sim.refresh(true, &out);
  EXPECT_NEAR(sim.physics().eta_r(out.total()[XZ]), expect, 1e-12);
}
