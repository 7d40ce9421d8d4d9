// Lees-Edwards bookkeeping (model.md §4, §10 item 9) and the virial across the boundary (item 10).
#include <gtest/gtest.h>

#include <cmath>

#include "engine/lees_edwards.hpp"
#include "engine/pair_forces.hpp"
#include "helpers.hpp"

using namespace thicken;
using namespace thicken::testing;

TEST(LeesEdwards, OffsetAndWrapKeepThePeculiarVelocity) {
  Box box;
  box.set_lengths(11.64, 11.64, 11.64);
  box.rate = 5.0;
  box.set_strain(5.0 * 0.3);
  EXPECT_NEAR(box.offset, 5.82, 1e-12);
  EXPECT_NEAR(box.velocity_jump(), 58.2, 1e-12);
  double x = 7.0, y = 1.0, z = 11.64 + 0.01, vx = 5.0 * z + 0.3;
  const double peculiar = vx - 5.0 * z;
  EXPECT_EQ(box.wrap(x, y, z, vx), 1);
  EXPECT_NEAR(x, 7.0 - 5.82, 1e-12);
  EXPECT_NEAR(z, 0.01, 1e-12);
  EXPECT_NEAR(vx - 5.0 * z, peculiar, 1e-12);
  // and back through the bottom
  z -= 0.02;
  const double peculiar2 = vx - 5.0 * z;
  EXPECT_EQ(box.wrap(x, y, z, vx), -1);
  EXPECT_NEAR(x, 7.0, 1e-12);
  EXPECT_NEAR(vx - 5.0 * z, peculiar2, 1e-12);
}

TEST(LeesEdwards, SeparationAndRelativeVelocityAgreeFromEitherCopy) {
  Box box;
  box.set_lengths(11.64, 11.64, 11.64);
  box.rate = 5.0;
  box.set_strain(1.5);
  // i near the top; j near the bottom, under i's image shifted by the offset.
  const double xi = 2.0, zi = 11.5, xj = std::fmod(2.3 - 5.82 + 11.64, 11.64), zj = 0.2;
  const double vxi = 5.0 * zi + 0.1, vxj = 5.0 * zj - 0.2;
  double dx = xj - xi, dy = 0.0, dz = zj - zi;
  const int s = box.minimum_image(dx, dy, dz);
  double ex = xi - xj, ey = 0.0, ez = zi - zj;
  const int t = box.minimum_image(ex, ey, ez);
  EXPECT_EQ(s, 1);
  EXPECT_EQ(t, -1);
  EXPECT_NEAR(dx, 0.3, 1e-12);
  EXPECT_NEAR(dz, 0.34, 1e-12);
  EXPECT_NEAR(dx, -ex, 1e-12);
  EXPECT_NEAR(dz, -ez, 1e-12);
  const double rel_ij = vxj - vxi + s * box.velocity_jump();
  const double rel_ji = vxi - vxj + t * box.velocity_jump();
  EXPECT_NEAR(rel_ij, -rel_ji, 1e-12);
  // In the image frame the relative velocity is the affine rate * dz plus the peculiar parts.
  EXPECT_NEAR(rel_ij, 5.0 * 0.34 - 0.3, 1e-9);
}

namespace {
// Stress of one overlapping pair along n = (1, 0, -1)/sqrt(2), with the pair inside the box or
// straddling the z boundary (j's copy wrapped to the bottom, shifted by the LE offset).
StressByTerm pair_virial(bool across) {
  Scene s = bare_scene();
  s.flow.rate = 0.0;
  s.contact.enabled = true;
  s.contact.k = 1e4;
  s.contact.mu = 0.0;
  const double L = 8.0, delta = 1e-3, r = 1 - delta;
  const double c = r / std::sqrt(2.0);
  const double zi = across ? L - 0.2 : 4.0;
  const double xi[3] = {3.0, 4.0, zi};
  double xj[3] = {3.0 + c, 4.0, zi - c};
  if (across) {  // put j above the top, then let the box wrap it with an offset
    xj[2] = zi + c;
    xj[0] = 3.0 - c;
  }
  InitialState st = two_particles(L, xi, xj);
  st.strain = across ? 0.37 : 0.0;  // any offset: the image is recomputed with it
  Simulation sim(s, st);
  StressByTerm out;
  sim.refresh(true, &out);
  return out;
}
}  // namespace

TEST(Virial, PairSignAndMagnitude) {
  // sigma_xz = +k delta r / (2V) > 0, sigma_xx = sigma_zz = -k delta r / (2V) (model.md §10 item 10).
  const double V = 512.0, expect = 1e4 * 1e-3 * (1 - 1e-3) / (2 * V);
  for (bool across : {false, true}) {
    const auto s = pair_virial(across).term[CONTACT];
    EXPECT_NEAR(s[XZ], expect, 1e-12) << "across = " << across;
    EXPECT_NEAR(s[XX], -expect, 1e-12);
    EXPECT_NEAR(s[ZZ], -expect, 1e-12);
    EXPECT_NEAR(s[YY], 0.0, 1e-15);
  }
}

TEST(LeesEdwards, TangentialSpringIsContinuousAcrossTheBoundary) {
  // A sticking contact straddles the z boundary and drifts up through it; j slides along y at 0.01
  // relative to i. In the image frame nothing else moves, so the spring follows the sticking
  // oscillator y'' = -k_t (2/m + 2 a^2/I) y (translation plus the spin the friction torques give
  // both spheres): y = 0.01 sin(w t) / w. A wrong image velocity (the jump is
  // rate * Lz = 6 here) would add ~6e-4 per step to a spring of ~1e-5.
  Scene s = bare_scene();
  s.flow.rate = 1.0;
  s.contact.enabled = true;
  s.contact.k = 100.0;
  s.contact.mu = 1.0;
  s.integrator.dt = 1e-4;
  const double L = 6.0, r = 0.999, nx = 0.6, nz = 0.8, strain0 = 0.3, offset = strain0 * L;
  const double zi = L - 0.01, xi = 2.0;
  double xj = xi + r * nx - offset, zj = zi + r * nz - L;  // j's copy below the top image
  xj -= L * std::floor(xj / L);
  const double a[3] = {xi, 3.0, zi}, b[3] = {xj, 3.0, zj};
  InitialState st = two_particles(L, a, b);
  st.strain = strain0;
  const double vxi = 0.0, vxj = vxi - s.flow.rate * L;  // j's image moves with i
  st.vx = {vxi, vxj}, st.vy = {0.0, 0.01}, st.vz = {1.0, 1.0};
  st.wx = {0, 0}, st.wy = {0, 0}, st.wz = {0, 0};
  Simulation sim(s, st);
  bool crossed = false;
  for (int k = 1; k <= 200; ++k) {
    sim.step(false);
    const auto& p = sim.particles();
    crossed = crossed || p.z[index_of(p, 0)] < 1.0;
    const auto& list = sim.pairs();
    ASSERT_EQ(list.pairs(), 1u);
    // The spring is j's contact point relative to i's, i the pair's row: the lower position, or the
    // particle in the top layer of cells when the pair straddles the z boundary.
    const std::size_t row_of_pair = list.row[1] > list.row[0] ? 0 : 1;
    const double sign = p.tag[row_of_pair] == 0 ? 1.0 : -1.0;
    const double w = std::sqrt(100.0 * (2.0 + 2 * 0.25 / 0.1)), expect = 0.01 * std::sin(w * sim.time()) / w;
    ASSERT_NEAR(sign * list.hy[0], expect, 1e-3 * expect + 1e-12) << "step " << k;
    ASSERT_NEAR(list.hx[0], 0.0, 1e-7);  // only the tilt of n by the y sliding projects into x, z
    ASSERT_NEAR(list.hz[0], 0.0, 1e-7);
  }
  EXPECT_TRUE(crossed);
}

TEST(LeesEdwards, WrapJustBelowZeroStaysConsistent) {
  // z = -1e-17 rounds to exactly Lz when Lz is added: the particle must stay in the image it was
  // shifted into (x + offset, v_x + jump), not fall back to z = 0 with the shifts applied.
  Box box;
  box.set_lengths(11.64, 11.64, 11.64);
  box.rate = 5.0;
  box.set_strain(0.5);
  double x = 3.0, y = 1.0, z = -1e-17, vx = 0.2;
  const double peculiar = vx - 5.0 * z;
  box.wrap(x, y, z, vx);
  EXPECT_LT(z, 11.64);
  EXPECT_GT(z, 11.63);
  EXPECT_NEAR(x, 3.0 + 5.82, 1e-12);
  EXPECT_NEAR(vx - 5.0 * z, peculiar, 1e-9);
}

TEST(LeesEdwards, BranchFreeWrapEqualsWrapBitForBit) {
  // The integrator's vectorised wrap_select against wrap, on positions inside, just outside, far
  // outside and on the edges of the box (including -1e-17, which rounds to Lz when shifted).
  Box box;
  box.set_lengths(11.64, 9.5, 13.0);
  box.rate = 5.0;
  box.set_strain(0.77);
  const double z_top = std::nextafter(box.L[2], 0.0);
  const double edges[] = {-1e-17, 0.0, -0.0, 1e-300, 0.3, 5.0, 9.5, 11.64, 13.0, -0.5, 13.4, 25.0, -12.9, 40.1};
  int cases = 0;
  for (double x0 : edges)
    for (double y0 : edges)
      for (double z0 : edges) {
        double x = x0, y = y0, z = z0, vx = 1.25;
        double xs = x0, ys = y0, zs = z0, vxs = 1.25;
        box.wrap(x, y, z, vx);
        box.wrap_select(xs, ys, zs, vxs, z_top);
        ASSERT_EQ(std::signbit(x), std::signbit(xs));
        ASSERT_EQ(x, xs) << x0 << " " << y0 << " " << z0;
        ASSERT_EQ(y, ys) << x0 << " " << y0 << " " << z0;
        ASSERT_EQ(z, zs) << x0 << " " << y0 << " " << z0;
        ASSERT_EQ(vx, vxs) << x0 << " " << y0 << " " << z0;
        ++cases;
      }
  EXPECT_EQ(cases, 14 * 14 * 14);
  for (double v : {-3.5, -3.0, -2.5, -0.5, -0.0, 0.0, 0.49999999999999994, 0.5, 2.5, 1e17, -1e17})
    EXPECT_EQ(Box::floor_select(v), std::floor(v)) << v;
}
