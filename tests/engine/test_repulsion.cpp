// The double-layer repulsion (model.md §1.6, engine/repulsion_law.hpp): one pair's force and virial
// against F_R exp(-h / lambda) worked out by hand, inside contact, beyond its cut and across the
// Lees-Edwards boundary; and on a dense state, every particle's repulsion against an O(N^2) sum over
// minimum images, the forces summing to zero (momentum), with and without the other terms.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "helpers.hpp"

using namespace thicken;
using namespace thicken::testing;

namespace {

constexpr double kL = 8.0, kForce = 37.0, kLength = 0.02;

Scene repulsive(bool lubrication) {
  Scene s = bare_scene();
  s.repulsion.force = kForce;
  s.repulsion.length = kLength;
  if (lubrication) s.lubrication.enabled = true, s.drag.eta0 = 1.0;  // at rest: no lubrication force
  return s;
}

// The force on i along n (n from i to j) at centre distance r: -F_R exp(-h / lambda), -F_R in
// contact, 0 from h = 7 lambda on.
double expected_along_n(double r) {
  const double h = r - 1.0;
  if (h >= kRepulsionReach * kLength) return 0.0;
  return -kForce * std::exp(-std::max(h, 0.0) / kLength);
}

struct PairResult {
  double fi[3], fj[3];
  StressByTerm stress;
};

PairResult pair(const Scene& s, double nx, double nz, double r, bool across) {
  const double zi = across ? (nz > 0 ? kL - 0.3 : 0.3) : 3.0;
  const double xi[3] = {3.0, 4.0, zi}, xj[3] = {3.0 + r * nx, 4.0, zi + r * nz};
  InitialState st = two_particles(kL, xi, xj);
  st.strain = across ? 0.37 : 0.0;  // the boundary's offset: the pair still meets at r
  Simulation sim(s, st);
  PairResult out;
  sim.refresh(true, &out.stress);
  const Particles& p = sim.particles();
  const std::size_t i = index_of(p, 0), j = index_of(p, 1);
  out.fi[0] = p.fx[i], out.fi[1] = p.fy[i], out.fi[2] = p.fz[i];
  out.fj[0] = p.fx[j], out.fj[1] = p.fy[j], out.fj[2] = p.fz[j];
  EXPECT_EQ(p.tx[i], 0.0);  // central: no torque
  EXPECT_EQ(p.ty[j], 0.0);
  return out;
}

}  // namespace

TEST(Repulsion, PairForceAndVirialAreTheHandValues) {
  const double s2 = 1 / std::sqrt(2.0);
  const double dirs[][2] = {{0.6, 0.8}, {s2, -s2}, {-0.8, 0.6}};
  for (bool lubrication : {false, true})
    for (const auto& d : dirs)
      for (double r : {0.995, 1.0, 1.003, 1.02, 1.05, 1.1, 1.139, 1.141, 1.2})
        for (bool across : {false, true}) {
          const PairResult res = pair(repulsive(lubrication), d[0], d[1], r, across);
          const double f = expected_along_n(r), n[3] = {d[0], 0.0, d[1]};
          const std::string what = "n = (" + std::to_string(d[0]) + ", 0, " + std::to_string(d[1]) +
                                   "), r = " + std::to_string(r) + (across ? ", across" : "") +
                                   (lubrication ? ", lubricated" : "");
          for (int a = 0; a < 3; ++a) {
            EXPECT_NEAR(res.fi[a], f * n[a], 1e-12 * kForce) << what << ", axis " << a;
            EXPECT_EQ(res.fj[a], -res.fi[a]) << what;  // equal and opposite, bit for bit
          }
          // sigma = (1/V) r sym(n (x) F_i) = (1/V) r f n n
          const double V = kL * kL * kL;
          const auto& rep = res.stress.term[REPULSION];
          EXPECT_NEAR(rep[XX], r * f * n[0] * n[0] / V, 1e-12 * kForce / V) << what;
          EXPECT_NEAR(rep[ZZ], r * f * n[2] * n[2] / V, 1e-12 * kForce / V) << what;
          EXPECT_NEAR(rep[XZ], r * f * n[0] * n[2] / V, 1e-12 * kForce / V) << what;
          EXPECT_EQ(rep[YY], 0.0) << what;
          if (f != 0.0) {
            EXPECT_LT(rep[XX] + rep[YY] + rep[ZZ], 0.0) << what;  // a repulsion: sigma's trace < 0
          }
          for (int t = 0; t < NTERMS; ++t) {
            if (t == REPULSION) continue;
            for (int c = 0; c < 6; ++c) EXPECT_EQ(res.stress.term[t][c], 0.0) << what << ", " << kTermNames[t];
          }
        }
}

TEST(Repulsion, DenseStateMatchesTheBruteForceSumAndConservesMomentum) {
  // A jittered lattice at phi 0.5: pairs in contact, inside the repulsion's range and beyond it.
  const InitialState st = jittered_lattice(6, 0.5, 0.12, 7);
  const double L = st.L[0];
  Scene s = repulsive(true);
  s.contact.enabled = true, s.contact.k = 1e4, s.contact.mu = 0.5;  // the other pair terms beside it
  Scene off = s;
  off.repulsion.force = 0.0;
  Simulation with(s, st), without(off, st);
  StressByTerm stress;
  with.refresh(true, &stress);
  without.refresh(false);
  // O(N^2) over minimum images (strain 0: a plain periodic box), by tag.
  const std::size_t n = st.x.size();
  std::vector<double> expect(3 * n, 0.0);
  double virial_xz = 0.0;
  std::size_t acting = 0;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      double d[3] = {st.x[j] - st.x[i], st.y[j] - st.y[i], st.z[j] - st.z[i]};
      for (double& c : d) c -= L * std::round(c / L);
      const double r = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
      const double f = expected_along_n(r);
      if (f == 0.0) continue;
      ++acting;
      for (int a = 0; a < 3; ++a) expect[3 * i + a] += f * d[a] / r, expect[3 * j + a] -= f * d[a] / r;
      virial_xz += 0.5 * (d[0] * f * d[2] / r + d[2] * f * d[0] / r);
    }
  ASSERT_GT(acting, n / 2);
  const Particles &p = with.particles(), &q = without.particles();
  double total[3] = {0, 0, 0}, scale = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t a = index_of(p, static_cast<std::int32_t>(k)), b = index_of(q, static_cast<std::int32_t>(k));
    const double got[3] = {p.fx[a] - q.fx[b], p.fy[a] - q.fy[b], p.fz[a] - q.fz[b]};
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], expect[3 * k + c], 1e-9 * kForce) << "tag " << k << ", axis " << c;
    total[0] += p.fx[a], total[1] += p.fy[a], total[2] += p.fz[a];
    scale += std::abs(p.fx[a]) + std::abs(p.fy[a]) + std::abs(p.fz[a]);
  }
  for (double t : total) EXPECT_LT(std::abs(t), 1e-12 * scale);  // every pair force is equal and opposite
  EXPECT_NEAR(stress.term[REPULSION][XZ], virial_xz / (L * L * L), 1e-12 * kForce * acting / (L * L * L));
}

TEST(Repulsion, OffComputesNothing) {
  // force = 0 is off: no term in the physics, no stress.
  const double s2 = 1 / std::sqrt(2.0);
  Scene s = repulsive(false);
  s.repulsion.force = 0.0;
  EXPECT_FALSE(make_physics(s).repulsion);
  const PairResult res = pair(s, s2, s2, 1.01, false);
  for (int a = 0; a < 3; ++a) EXPECT_EQ(res.fi[a], 0.0);
  for (int c = 0; c < 6; ++c) EXPECT_EQ(res.stress.term[REPULSION][c], 0.0);
}

TEST(Repulsion, RangeLongerThanTheLubricationsIsRefused) {
  Scene s = repulsive(true);
  s.repulsion.length = 0.04;  // 7 lambda = 0.28 d > max_gap a = 0.25 d
  EXPECT_THROW(make_physics(s), InputError);
  s.lubrication.max_gap = 0.6;
  EXPECT_NO_THROW(make_physics(s));
  Scene dry = repulsive(false);  // without lubrication the repulsion sets the pair list's range
  dry.repulsion.length = 0.04;
  EXPECT_DOUBLE_EQ(make_physics(dry).cutoff, 1.0 + kRepulsionReach * 0.04);
}
