// The optimised pair path (cell list, Verlet half list, gather) against an O(N^2) reference written
// independently from model.md §1, on a dense random sheared configuration; momentum conservation.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "engine/pair_forces.hpp"
#include "engine/pair_list.hpp"
#include "helpers.hpp"

using namespace thicken;
using namespace thicken::testing;

namespace {

struct Ref {
  std::vector<double> f, t;  // by tag, 3 per particle
};

// Straight from the formulas: every pair of particles, LE minimum image by brute force over images.
Ref reference(const Particles& p, const Box& box, const Physics& ph) {
  const std::size_t n = p.size();
  Ref out{std::vector<double>(3 * n, 0.0), std::vector<double>(3 * n, 0.0)};
  const double a = 0.5;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      if (i == j) continue;
      // the nearest image of j among all 27 shifted copies
      double best = 1e300, r[3] = {0, 0, 0};
      int best_s = 0;
      for (int sz = -1; sz <= 1; ++sz)
        for (int sy = -1; sy <= 1; ++sy)
          for (int sx = -2; sx <= 2; ++sx) {
            const double d[3] = {p.x[j] + sx * box.L[0] + sz * box.offset - p.x[i], p.y[j] + sy * box.L[1] - p.y[i],
                                 p.z[j] + sz * box.L[2] - p.z[i]};
            const double d2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
            if (d2 < best) best = d2, r[0] = d[0], r[1] = d[1], r[2] = d[2], best_s = sz;
          }
      const double dist = std::sqrt(best);
      if (dist >= ph.cutoff) continue;
      const double nv[3] = {r[0] / dist, r[1] / dist, r[2] / dist};
      const double dv[3] = {p.vx[j] - p.vx[i] + best_s * box.velocity_jump(), p.vy[j] - p.vy[i], p.vz[j] - p.vz[i]};
      const double ws[3] = {p.wx[i] + p.wx[j], p.wy[i] + p.wy[j], p.wz[i] + p.wz[j]};
      const double wd[3] = {p.wx[i] - p.wx[j], p.wy[i] - p.wy[j], p.wz[i] - p.wz[j]};
      const double cr[3] = {ws[1] * nv[2] - ws[2] * nv[1], ws[2] * nv[0] - ws[0] * nv[2], ws[0] * nv[1] - ws[1] * nv[0]};
      double du[3], vn = 0;
      for (int k = 0; k < 3; ++k) du[k] = dv[k] - a * cr[k], vn += dv[k] * nv[k];
      double ut[3];
      for (int k = 0; k < 3; ++k) ut[k] = du[k] - vn * nv[k];
      double F[3] = {0, 0, 0}, Fsh[3] = {0, 0, 0}, Tp[3] = {0, 0, 0};
      if (dist < 1.0)
        for (int k = 0; k < 3; ++k) F[k] -= ph.kn * (1 - dist) * nv[k];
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

}  // namespace

TEST(ReferenceForces, CellListPathEqualsBruteForceOnDenseShearedState) {
  Scene s = bare_scene();
  s.flow.rate = 3.0;
  s.contact.enabled = true;
  s.contact.k0 = 1e3;
  s.contact.mu = 0.0;  // springs need history; checked in test_friction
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
  const Ref ref = reference(p, box, ph);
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
