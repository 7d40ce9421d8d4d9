// The optimised pair path (cell list, Verlet half list, gather) against an O(N^2) reference written
// independently from model.md §1, on a dense random sheared configuration, without and with
// friction (one step from a known spring state); momentum conservation.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <map>
#include <random>
#include <utility>

#include "engine/pair_forces.hpp"
#include "engine/pair_list.hpp"
#include "helpers.hpp"

using namespace thicken;
using namespace thicken::testing;

namespace {

struct Ref {
  std::vector<double> f, t;  // by tag, 3 per particle
};

// The nearest image of j seen from i among the shifted copies, by brute force: its squared
// distance, the separation r and the copy's z shift.
double nearest_image(const Particles& p, const Box& box, std::size_t i, std::size_t j, double r[3], int& best_s) {
  double best = 1e300;
  for (int sz = -1; sz <= 1; ++sz)
    for (int sy = -1; sy <= 1; ++sy)
      for (int sx = -2; sx <= 2; ++sx) {
        const double d[3] = {p.x[j] + sx * box.L[0] + sz * box.offset - p.x[i], p.y[j] + sy * box.L[1] - p.y[i],
                             p.z[j] + sz * box.L[2] - p.z[i]};
        const double d2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
        if (d2 < best) best = d2, r[0] = d[0], r[1] = d[1], r[2] = d[2], best_s = sz;
      }
  return best;
}

// Straight from the formulas: every pair of particles, LE minimum image by brute force over images;
// dashpot: the normal contact dashpot's resistance (0 = none).
Ref reference(const Particles& p, const Box& box, const Physics& ph, double dashpot = 0.0) {
  const std::size_t n = p.size();
  Ref out{std::vector<double>(3 * n, 0.0), std::vector<double>(3 * n, 0.0)};
  const double a = 0.5;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      if (i == j) continue;
      double r[3];
      int best_s = 0;
      const double best = nearest_image(p, box, i, j, r, best_s);
      const double dist = std::sqrt(best);
      if (dist >= ph.cutoff) continue;
      const double nv[3] = {r[0] / dist, r[1] / dist, r[2] / dist};
      const double dv[3] = {p.vx[j] - p.vx[i] + best_s * box.velocity_jump(), p.vy[j] - p.vy[i], p.vz[j] - p.vz[i]};
      const double ws[3] = {p.wx[i] + p.wx[j], p.wy[i] + p.wy[j], p.wz[i] + p.wz[j]};
      const double wd[3] = {p.wx[i] - p.wx[j], p.wy[i] - p.wy[j], p.wz[i] - p.wz[j]};
      const double cr[3] = {ws[1] * nv[2] - ws[2] * nv[1], ws[2] * nv[0] - ws[0] * nv[2],
                            ws[0] * nv[1] - ws[1] * nv[0]};
      double du[3], vn = 0;
      for (int k = 0; k < 3; ++k) du[k] = dv[k] - a * cr[k], vn += dv[k] * nv[k];
      double ut[3];
      for (int k = 0; k < 3; ++k) ut[k] = du[k] - vn * nv[k];
      double F[3] = {0, 0, 0}, Fsh[3] = {0, 0, 0}, Tp[3] = {0, 0, 0};
      if (dist < 1.0)
        for (int k = 0; k < 3; ++k) F[k] += (dashpot * vn - ph.kn * (1 - dist)) * nv[k];
      const double xi = std::max(2 * (dist - 1), 0.0) + ph.lub_delta;
      const double L = xi < 1 ? std::log(1 / xi) : 0.0;
      const double eta6 = 6 * M_PI * ph.eta0;
      double wn = 0;
      for (int k = 0; k < 3; ++k) wn += wd[k] * nv[k];
      for (int k = 0; k < 3; ++k) {
        Fsh[k] = eta6 * (a / 6) * L * ut[k];
        F[k] += eta6 * (a / 4) / xi * vn * nv[k] + Fsh[k];
        Tp[k] = -eta6 * (a * a * a / 10) * L * (wd[k] - wn * nv[k]);
      }
      const double tq[3] = {a * (nv[1] * Fsh[2] - nv[2] * Fsh[1]), a * (nv[2] * Fsh[0] - nv[0] * Fsh[2]),
                            a * (nv[0] * Fsh[1] - nv[1] * Fsh[0])};
      const int ti = p.tag[i];
      for (int k = 0; k < 3; ++k) {
        out.f[3 * ti + k] += F[k];
        out.t[3 * ti + k] += tq[k] + Tp[k];  // shear torque is the same on both, pump opposite
      }
    }
  return out;
}

// The pair's spring as seen from the first tag: j's contact point relative to i's.
using SpringMap = std::map<std::pair<int, int>, std::array<double, 3>>;

// Friction alone (model.md §1.3), from the springs before the step: for every ordered pair in
// contact, h = h0 + du_t dt, projected onto the plane normal to n, capped at |k_t h| <= mu k delta;
// F_i = k_t h, torques a n x F_i on both. Pairs out of contact keep no spring. Returns the forces
// and torques by tag and the springs after the step (by ordered tag pair). With cap_total the cap is
// mu |k delta - dashpot vn|, the whole normal force (LAMMPS' gran/hooke/history).
Ref reference_friction(const Particles& p, const Box& box, const Physics& ph, const SpringMap& before, double dt,
                       SpringMap& after, int& capped, double dashpot = 0.0, bool cap_total = false) {
  const std::size_t n = p.size();
  Ref out{std::vector<double>(3 * n, 0.0), std::vector<double>(3 * n, 0.0)};
  const double a = 0.5;
  capped = 0;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      if (i == j) continue;
      double r[3];
      int best_s = 0;
      const double best = nearest_image(p, box, i, j, r, best_s);
      const double dist = std::sqrt(best);
      if (dist >= 1.0) continue;
      const double nv[3] = {r[0] / dist, r[1] / dist, r[2] / dist};
      const double dv[3] = {p.vx[j] - p.vx[i] + best_s * box.velocity_jump(), p.vy[j] - p.vy[i], p.vz[j] - p.vz[i]};
      const double ws[3] = {p.wx[i] + p.wx[j], p.wy[i] + p.wy[j], p.wz[i] + p.wz[j]};
      const double cr[3] = {ws[1] * nv[2] - ws[2] * nv[1], ws[2] * nv[0] - ws[0] * nv[2],
                            ws[0] * nv[1] - ws[1] * nv[0]};
      double du[3], vn = 0;
      for (int k = 0; k < 3; ++k) du[k] = dv[k] - a * cr[k], vn += dv[k] * nv[k];
      const auto key = std::make_pair(int(p.tag[i]), int(p.tag[j]));
      const auto it = before.find(key);
      std::array<double, 3> h = it == before.end() ? std::array<double, 3>{0, 0, 0} : it->second;
      double hn = 0;
      for (int k = 0; k < 3; ++k) h[k] += (du[k] - vn * nv[k]) * dt, hn += h[k] * nv[k];
      for (int k = 0; k < 3; ++k) h[k] -= hn * nv[k];
      const double ft = ph.kt * std::sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2]);
      const double cap = ph.mu * (cap_total ? std::abs(ph.kn * (1 - dist) - dashpot * vn) : ph.kn * (1 - dist));
      if (ft > cap) {
        for (double& c : h) c *= cap / ft;
        ++capped;
      }
      after[key] = h;
      const double F[3] = {ph.kt * h[0], ph.kt * h[1], ph.kt * h[2]};
      const double tq[3] = {a * (nv[1] * F[2] - nv[2] * F[1]), a * (nv[2] * F[0] - nv[0] * F[2]),
                            a * (nv[0] * F[1] - nv[1] * F[0])};
      const int ti = p.tag[i];
      for (int k = 0; k < 3; ++k) out.f[3 * ti + k] += F[k], out.t[3 * ti + k] += tq[k];
    }
  capped /= 2;  // every pair was seen from both sides
  return out;
}

}  // namespace

// The pass against the reference on a dense sheared state, with a contact dashpot of this damping
// ratio (0 = none).
static void expect_pass_equals_reference(double damping_ratio) {
  Scene s = bare_scene();
  s.flow.rate = 3.0;
  s.contact.enabled = true;
  s.contact.k0 = 1e3;
  s.contact.mu = 0.0;  // springs need history; checked in test_friction
  s.contact.damping_ratio = damping_ratio;
  s.lubrication.enabled = true;
  s.drag.eta0 = 1.0;
  const Physics ph = make_physics(s);
  InitialState st = jittered_lattice(9, 0.56, 0.12, 3);  // 729 particles, many contacts
  Particles p;
  p.resize(st.x.size());
  Box box;
  box.set_lengths(st.L[0], st.L[1], st.L[2]);
  box.rate = 3.0;
  box.set_strain(0.737);  // a generic LE offset
  std::mt19937_64 rng(5);
  std::normal_distribution<double> g;
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.x[i] = st.x[i], p.y[i] = st.y[i], p.z[i] = st.z[i];
    p.vx[i] = 3.0 * p.z[i] + g(rng), p.vy[i] = g(rng), p.vz[i] = g(rng);
    p.wx[i] = g(rng), p.wy[i] = 1.5 + g(rng), p.wz[i] = g(rng);
  }
  PairList list;
  PairListBuilder builder;
  builder.rebuild(p, box, ph.cutoff + ph.skin, 0.737, list);
  PairForces forces(ph, 1);
  const auto res = forces.compute(p, box, list, 1, 0.0, false);
  EXPECT_GT(res.contacts, 100);
  // The dashpot resistance of a pair of reduced mass m/2: 2 zeta sqrt(k m/2) (model.md's damping ratio).
  const Ref ref = reference(p, box, ph, 2 * damping_ratio * std::sqrt(ph.kn * 0.5));
  double fmax = 0;
  for (double v : ref.f) fmax = std::max(fmax, std::abs(v));
  for (std::size_t i = 0; i < p.size(); ++i) {
    const int t = p.tag[i];
    ASSERT_NEAR(p.fx[i], ref.f[3 * t], 1e-9 * fmax) << "tag " << t;
    ASSERT_NEAR(p.fy[i], ref.f[3 * t + 1], 1e-9 * fmax);
    ASSERT_NEAR(p.fz[i], ref.f[3 * t + 2], 1e-9 * fmax);
    ASSERT_NEAR(p.tx[i], ref.t[3 * t], 1e-9 * fmax);
    ASSERT_NEAR(p.ty[i], ref.t[3 * t + 1], 1e-9 * fmax);
    ASSERT_NEAR(p.tz[i], ref.t[3 * t + 2], 1e-9 * fmax);
  }
  // Newton's third law: pair forces sum to zero.
  double sum[3] = {0, 0, 0};
  for (std::size_t i = 0; i < p.size(); ++i) sum[0] += p.fx[i], sum[1] += p.fy[i], sum[2] += p.fz[i];
  for (double v : sum) EXPECT_NEAR(v, 0.0, 1e-10 * fmax * std::sqrt(double(p.size())));
}

TEST(ReferenceForces, CellListPathEqualsBruteForceOnDenseShearedState) { expect_pass_equals_reference(0.0); }

// The normal dashpot inside contact (contact.damping_ratio) adds 2 zeta sqrt(k m/2) vn n on every
// touching pair and nothing elsewhere.
TEST(ReferenceForces, ContactDashpotEqualsBruteForce) { expect_pass_equals_reference(0.8); }

// The dense sheared state of the test above with friction (mu = 0.7, k_t = 0.6 k), one pass from
// springs set by hand: on every contact a random spring of 0 to 2 times the Coulomb length
// mu k delta / k_t (about half of them slide and are rescaled onto the cone), and on half the
// listed pairs out of contact a spring left over that must die. The pass's forces, torques and
// springs after the step against the O(N^2) reference; with a contact dashpot of this damping ratio,
// and its force in the Coulomb cap or not (validation.friction_cap_with_dashpot).
static void expect_friction_equals_reference(double damping_ratio, bool cap_with_dashpot) {
  Scene s = bare_scene();
  s.flow.rate = 3.0;
  s.contact.enabled = true;
  s.contact.k0 = 1e3;
  s.contact.kt_ratio = 0.6;
  s.contact.mu = 0.7;
  s.contact.damping_ratio = damping_ratio;
  s.validation.friction_cap_with_dashpot = cap_with_dashpot;
  s.lubrication.enabled = true;
  s.drag.eta0 = 1.0;
  const Physics ph = make_physics(s);
  const double dashpot = 2 * damping_ratio * std::sqrt(ph.kn * 0.5);
  InitialState st = jittered_lattice(9, 0.56, 0.12, 3);
  Particles p;
  p.resize(st.x.size());
  Box box;
  box.set_lengths(st.L[0], st.L[1], st.L[2]);
  box.rate = 3.0;
  box.set_strain(0.737);
  std::mt19937_64 rng(7);
  std::normal_distribution<double> g;
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.x[i] = st.x[i], p.y[i] = st.y[i], p.z[i] = st.z[i];
    p.vx[i] = 3.0 * p.z[i] + g(rng), p.vy[i] = g(rng), p.vz[i] = g(rng);
    p.wx[i] = g(rng), p.wy[i] = 1.5 + g(rng), p.wz[i] = g(rng);
  }
  PairList list;
  PairListBuilder builder;
  builder.rebuild(p, box, ph.cutoff + ph.skin, 0.737, list);
  SpringMap before;
  int contacts = 0, doomed = 0, multi_rows = 0;
  std::vector<int> row_contacts(p.size(), 0);
  for (std::size_t q = 0; q < list.pairs(); ++q) {
    const int i = list.pair_row[q], j = list.col[q];
    double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i], dz = p.z[j] - p.z[i];
    box.minimum_image(dx, dy, dz);
    const double overlap = 1 - std::sqrt(dx * dx + dy * dy + dz * dz);
    std::array<double, 3> h = {g(rng), g(rng), g(rng)};
    const double len = std::sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2]);
    const double size = overlap > 0 ? 2 * u(rng) * ph.mu * ph.kn * overlap / ph.kt : (u(rng) < 0.5 ? 1e-2 : 0.0);
    for (double& c : h) c *= size / len;
    if (overlap > 0)
      ++contacts, ++row_contacts[i];
    else if (size > 0)
      ++doomed;
    list.hx[q] = h[0], list.hy[q] = h[1], list.hz[q] = h[2];
    before[{p.tag[i], p.tag[j]}] = h;
    before[{p.tag[j], p.tag[i]}] = {-h[0], -h[1], -h[2]};
  }
  set_spring_flags(list);
  for (int c : row_contacts) multi_rows += c > 1;
  const double dt = 1e-3;  // spring increments du_t dt ~ 1e-3 against springs of ~0.05
  PairForces forces(ph, 1);
  const auto res = forces.compute(p, box, list, 1, dt, false);
  ASSERT_EQ(res.contacts, contacts);
  const Ref ref = reference(p, box, ph, dashpot);
  SpringMap after;
  int capped = 0;
  const Ref fr = reference_friction(p, box, ph, before, dt, after, capped, dashpot, cap_with_dashpot);
  // Every path is exercised: sliding and sticking springs, springs that die, rows with several contacts.
  EXPECT_GT(capped, 50);
  EXPECT_GT(contacts - capped, 50);
  EXPECT_GT(doomed, 100);
  EXPECT_GT(multi_rows, 50);
  double fmax = 0;
  for (std::size_t k = 0; k < ref.f.size(); ++k) fmax = std::max(fmax, std::abs(ref.f[k] + fr.f[k]));
  for (std::size_t i = 0; i < p.size(); ++i) {
    const int t = p.tag[i];
    ASSERT_NEAR(p.fx[i], ref.f[3 * t] + fr.f[3 * t], 1e-9 * fmax) << "tag " << t;
    ASSERT_NEAR(p.fy[i], ref.f[3 * t + 1] + fr.f[3 * t + 1], 1e-9 * fmax);
    ASSERT_NEAR(p.fz[i], ref.f[3 * t + 2] + fr.f[3 * t + 2], 1e-9 * fmax);
    ASSERT_NEAR(p.tx[i], ref.t[3 * t] + fr.t[3 * t], 1e-9 * fmax);
    ASSERT_NEAR(p.ty[i], ref.t[3 * t + 1] + fr.t[3 * t + 1], 1e-9 * fmax);
    ASSERT_NEAR(p.tz[i], ref.t[3 * t + 2] + fr.t[3 * t + 2], 1e-9 * fmax);
  }
  // The springs left for the next step: the reference's on contacts, exactly zero elsewhere.
  int alive = 0;
  for (std::size_t q = 0; q < list.pairs(); ++q) {
    const auto it = after.find({p.tag[list.pair_row[q]], p.tag[list.col[q]]});
    if (it == after.end()) {
      ASSERT_EQ(list.hx[q], 0.0) << "pair " << q << " out of contact kept its spring";
      ASSERT_EQ(list.hy[q], 0.0);
      ASSERT_EQ(list.hz[q], 0.0);
      continue;
    }
    ++alive;
    const double scale = 1e-12 * (1 + std::abs(it->second[0]) + std::abs(it->second[1]) + std::abs(it->second[2]));
    ASSERT_NEAR(list.hx[q], it->second[0], scale) << "pair " << q;
    ASSERT_NEAR(list.hy[q], it->second[1], scale);
    ASSERT_NEAR(list.hz[q], it->second[2], scale);
  }
  EXPECT_EQ(alive, contacts);
}

TEST(ReferenceForces, FrictionFromAKnownSpringStateEqualsBruteForce) { expect_friction_equals_reference(0.0, false); }

// The dashpot's force enters the Coulomb cap only under validation.friction_cap_with_dashpot.
TEST(ReferenceForces, FrictionWithADashpotEqualsBruteForce) {
  expect_friction_equals_reference(0.8, false);
  expect_friction_equals_reference(0.8, true);
}

TEST(ReferenceForces, MomentumConservedWithFrictionAndPairNoise) {
  Scene s = bare_scene();
  s.flow.rate = 1.0;
  s.contact.enabled = true;
  s.contact.k0 = 1e4;
  s.lubrication.enabled = true;
  s.drag.eta0 = 1.0;
  s.thermal.kT = 1.0;
  s.thermal.lubrication_noise = true;
  s.integrator.dt = 1e-4;
  InitialState st = jittered_lattice(8, 0.56, 0.1, 9);
  Simulation sim(s, st);
  for (int k = 0; k < 20; ++k) {
    sim.step(false);
    const auto& p = sim.particles();
    double sum[3] = {0, 0, 0}, big = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      sum[0] += p.fx[i], sum[1] += p.fy[i], sum[2] += p.fz[i];
      big = std::max(big, std::abs(p.fx[i]));
    }
    for (double v : sum) ASSERT_NEAR(v, 0.0, 1e-11 * big * p.size());
  }
}

TEST(ReferenceForces, PassReportsANonFiniteForceAndOnlyThen) {
  // 729 particles, so the pass runs in chunks (and threads); one velocity set to NaN or Inf makes
  // the lubrication force of its pairs non-finite, which the pass must report whichever row it is in.
  Scene s = bare_scene();
  s.flow.rate = 1.0;
  s.contact.enabled = true;
  s.contact.mu = 0.0;  // no springs: a NaN velocity would leave NaN in them for the next pass
  s.lubrication.enabled = true;
  s.drag.eta0 = 1.0;
  const Physics ph = make_physics(s);
  InitialState st = jittered_lattice(9, 0.56, 0.1, 4);
  Particles p;
  p.resize(st.x.size());
  Box box;
  box.set_lengths(st.L[0], st.L[1], st.L[2]);
  for (std::size_t i = 0; i < p.size(); ++i) p.x[i] = st.x[i], p.y[i] = st.y[i], p.z[i] = st.z[i];
  PairList list;
  PairListBuilder builder;
  builder.rebuild(p, box, ph.cutoff + ph.skin, 0.0, list);
  PairForces forces(ph, 1);
  EXPECT_TRUE(forces.compute(p, box, list, 1, 0.0, false).finite);
  for (std::size_t bad : {std::size_t(0), p.size() / 2, p.size() - 1}) {
    for (double v : {std::nan(""), HUGE_VAL, -HUGE_VAL}) {
      const double keep = p.vy[bad];
      p.vy[bad] = v;
      EXPECT_FALSE(forces.compute(p, box, list, 1, 0.0, false).finite) << "particle " << bad << ", v " << v;
      p.vy[bad] = keep;
    }
  }
  EXPECT_TRUE(forces.compute(p, box, list, 1, 0.0, false).finite);
}
