// A Hookean head-on collision: contact time, restitution and peak overlap (model.md §10 item 7).
#include <gtest/gtest.h>

#include <cmath>

#include "helpers.hpp"

using namespace thicken;
using namespace thicken::testing;

namespace {

struct Collision {
  double duration, restitution, max_overlap;
};

// Two spheres just touching, approaching at relative speed v0 along x. Steps until they part and
// measures the time in contact (interpolated at the crossings), the exit speed and the peak overlap.
Collision collide(Scene s, double v0, double k = 5e7) {
  s.contact.enabled = true;
  s.contact.k = k;
  s.contact.mu = 0.0;
  const double mu_m = 0.5;
  s.integrator.dt = M_PI * std::sqrt(mu_m / k) / 400;
  const double a[3] = {3.0, 4.0, 4.0}, b[3] = {4.0, 4.0, 4.0};
  InitialState st = two_particles(8.0, a, b);
  st.vx = {0.5 * v0, -0.5 * v0}, st.vy = {0, 0}, st.vz = {0, 0};
  st.wx = {0, 0}, st.wy = {0, 0}, st.wz = {0, 0};
  Simulation sim(s, st);
  auto gap_and_speed = [&](double& gap, double& speed) {
    const auto& p = sim.particles();
    const std::size_t i = index_of(p, 0), j = index_of(p, 1);
    gap = (p.x[j] - p.x[i]) - 1.0;
    speed = p.vx[j] - p.vx[i];
  };
  double gap, speed, prev_gap = 0, max_overlap = 0, t_in = 0, t_out = -1, exit_speed = 0;
  gap_and_speed(prev_gap, speed);
  for (int k2 = 1; k2 < 100000; ++k2) {
    sim.step(false);
    gap_and_speed(gap, speed);
    max_overlap = std::max(max_overlap, -gap);
    if (prev_gap >= 0 && gap < 0) t_in = sim.time() - sim.dt() * gap / (gap - prev_gap);
    if (prev_gap < 0 && gap >= 0) {
      t_out = sim.time() - sim.dt() * gap / (gap - prev_gap);
      exit_speed = speed;
      break;
    }
    prev_gap = gap;
  }
  return {t_out - t_in, exit_speed / v0, max_overlap};
}

}  // namespace

TEST(Collision, UndampedHookean) {
  const auto c = collide(bare_scene(), 1.0);
  EXPECT_NEAR(c.duration, 3.1416e-4, 3.1416e-4 * 5e-3);
  EXPECT_NEAR(c.restitution, 1.0, 1e-3);
  EXPECT_NEAR(c.max_overlap, 1.0e-4, 1e-4 * 5e-3);
}

TEST(Collision, LubricationDampedAtContact) {
  // Inside contact the squeeze resistance sits at its contact value C = 2356.19 (eta0 = 1), and the
  // Stokes drag adds zeta/2 to the relative motion: a linear damped oscillator with
  // e = exp(-pi c / sqrt(1 - c^2)), c = C_eff / (2 sqrt(k mu_m)) -> 0.4669 without the drag share.
  Scene s = bare_scene();
  s.lubrication.enabled = true;
  s.drag.eta0 = 1.0;
  const double C = 1.5 * M_PI * 0.25 / 5e-4, zeta = 3 * M_PI;
  const double c = (C + zeta / 2) / (2 * std::sqrt(5e7 * 0.5));
  const double e = std::exp(-M_PI * c / std::sqrt(1 - c * c));
  const double c0 = C / (2 * std::sqrt(5e7 * 0.5));
  EXPECT_NEAR(std::exp(-M_PI * c0 / std::sqrt(1 - c0 * c0)), 0.4669, 1e-4);
  const auto r = collide(s, 1.0);
  EXPECT_NEAR(r.restitution, e, 5e-3);
  EXPECT_NEAR(r.duration, M_PI / (std::sqrt(5e7 / 0.5) * std::sqrt(1 - c * c)), 3e-6);
}

TEST(Collision, ContactDashpotSetsTheRestitutionWhateverTheStiffness) {
  // A spring and a dashpot of damping ratio zeta (contact.damping_ratio): the pair is a damped
  // oscillator of frequency omega = sqrt(k / mu_m), e = exp(-pi zeta / sqrt(1 - zeta^2)) and a time in
  // contact pi / (omega sqrt(1 - zeta^2)), with no lubrication and no drag: e is the same at k and
  // 100 k (a lubrication film's e tends to 1 as k grows, LubricationDampedAtContact).
  for (double k : {5e7, 5e9})
    for (double zeta : {0.2, 0.5}) {
      Scene s = bare_scene();
      s.contact.damping_ratio = zeta;
      const double e = std::exp(-M_PI * zeta / std::sqrt(1 - zeta * zeta));
      const auto r = collide(s, 1.0, k);
      EXPECT_NEAR(r.restitution, e, 5e-3) << "zeta " << zeta << " k " << k;
      EXPECT_NEAR(r.duration, M_PI / (std::sqrt(k / 0.5) * std::sqrt(1 - zeta * zeta)), 3e-6 * std::sqrt(5e7 / k))
          << "zeta " << zeta << " k " << k;
    }
}
