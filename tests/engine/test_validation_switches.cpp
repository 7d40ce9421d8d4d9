// The [validation] switches reproduce the LAMMPS peer's artefacts (docs/validation.md). Each is
// checked against the value LAMMPS gives for the same configuration, or against what the artefact
// does by definition: the rotation reference's torque on a sphere at rest, the one-body
// stresslet's 2.5 phi, the unsymmetrised xz of a pair, and independent noise across a face.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "engine/boundary_noise.hpp"
#include "engine/pair_forces.hpp"
#include "engine/pair_list.hpp"
#include "helpers.hpp"

using namespace thicken;
using namespace thicken::testing;

namespace {

// The torque_y on one sphere at rest (w = 0) on its streamline at rate 1 in a box of edge L: the
// rotational drag's rate of change of spin over a tiny first step, times I.
double torque_at_rest(double L, bool lammps) {
  Scene s = bare_scene();
  s.flow.rate = 1.0;
  s.drag.eta0 = 1.0;
  s.validation.lammps_rotation = lammps;
  s.system.L = L;
  s.integrator.dt = 1e-7;
  InitialState st;
  st.L[0] = st.L[1] = st.L[2] = L;
  st.x = {0.5 * L}, st.y = {0.5 * L}, st.z = {0.5 * L};
  st.wx = {0.0}, st.wy = {0.0}, st.wz = {0.0};
  Simulation sim(s, st);
  sim.step(false);
  return sim.physics().inertia * sim.particles().wy[0] / s.integrator.dt;
}

}  // namespace

TEST(ValidationSwitches, LammpsRotationTorqueGrowsWithTheBox) {
  // LAMMPS (lmp, a one-atom box, fix deform xz erate 1): torque_y 15.708 at Lz = 10 and 31.416 at
  // Lz = 20, RT0 0.5 rate Lz with RT0 = 8 pi eta0 a^3 = pi; model.md's value is RT0 rate / 2 = 1.571.
  // Over a step of 1e-7 the exact drag decay changes these by 1.6e-6 relative.
  EXPECT_NEAR(torque_at_rest(10.0, true), 15.708, 2e-3);
  EXPECT_NEAR(torque_at_rest(20.0, true), 31.416, 3e-3);
  EXPECT_NEAR(torque_at_rest(10.0, false), 1.5708, 2e-4);
  EXPECT_NEAR(torque_at_rest(20.0, false), 1.5708, 2e-4);
}

TEST(ValidationSwitches, OneBodyStressletAddsEinsteinsTerm) {
  // The stresslet is a stress term only: the trajectories are the same bits, and eta_r differs by
  // 2.5 phi exactly (LAMMPS: RS0 rate/2 per sphere, RS0 = (20/3) pi eta0 a^3).
  Scene s = bare_scene();
  s.flow.rate = 2.0;
  s.contact.enabled = true;
  s.contact.k0 = 1e4;
  s.lubrication.enabled = true;
  s.drag.eta0 = 1.0;
  s.thermal.kT = 1.0;
  const InitialState st = jittered_lattice(5, 0.5, 0.1, 3);
  const double phi = st.x.size() * M_PI / 6 / (st.L[0] * st.L[1] * st.L[2]);
  Scene on = s;
  on.validation.one_body_stresslet = true;
  Simulation a(s, st), b(on, st);
  for (int k = 0; k < 20; ++k) {
    StressByTerm sa, sb;
    a.step(true, &sa);
    b.step(true, &sb);
    const double eta_a = a.physics().eta_r(sa.total()[XZ]), eta_b = b.physics().eta_r(sb.total()[XZ]);
    ASSERT_NEAR(eta_b - eta_a, 2.5 * phi, 1e-9 * (1 + std::abs(eta_a))) << "step " << k;
    for (int c = 0; c < 6; ++c)
      if (c != XZ) {
        ASSERT_EQ(sa.total()[c], sb.total()[c]);
      }
  }
  for (std::size_t i = 0; i < st.x.size(); ++i) ASSERT_EQ(a.particles().x[i], b.particles().x[i]);
}

namespace {

struct PairXz {
  Stress by_term{};    // xz of each term
  double antisym = 0;  // (dx F_z - dz F_x) / (2 V) of the final state, F the force on the first sphere
};

// One lubricated, frictional, overlapping pair along `axis` (0: x, 2: z), the second sphere sliding
// past the first perpendicular to the line of centres, after one step (the spring has grown).
PairXz pair_xz(int axis, bool unsym) {
  Scene s = bare_scene();
  s.contact.enabled = true;
  s.contact.k = 1e3;
  s.contact.mu = 1.0;
  s.lubrication.enabled = true;
  s.drag.eta0 = 1.0;
  s.validation.unsymmetrised_xz = unsym;
  const double L = 6.0, r = 0.99;
  double xi[3] = {3.0, 3.0, 3.0}, xj[3] = {3.0, 3.0, 3.0};
  xj[axis] += r;
  InitialState st = two_particles(L, xi, xj);
  const int slide = axis == 0 ? 2 : 0;  // the other of x and z
  st.vx = {0.0, slide == 0 ? 1.0 : 0.0}, st.vy = {0.0, 0.0}, st.vz = {0.0, slide == 2 ? 1.0 : 0.0};
  Simulation sim(s, st);
  StressByTerm acc;
  sim.step(true, &acc);
  PairXz out;
  for (int t = 0; t < NTERMS; ++t) out.by_term[t] = acc.term[t][XZ];
  const Particles& p = sim.particles();
  const std::size_t i = index_of(p, 0), j = index_of(p, 1);
  const double dx = p.x[j] - p.x[i], dz = p.z[j] - p.z[i];  // no image: both inside the box
  out.antisym = 0.5 * (dx * p.fz[i] - dz * p.fx[i]) / (L * L * L);
  return out;
}

double total(const Stress& xz) {
  double s = 0;
  for (double v : xz) s += v;
  return s;
}

}  // namespace

TEST(ValidationSwitches, UnsymmetrisedXzIsDxTimesFz) {
  // LAMMPS' xz is (1/V) dx F_z: the symmetric part plus (dx F_z - dz F_x) / 2V, with the same
  // trajectory (a stress-only switch). Along z (dx ~ 0) the sliding forces are along x and LAMMPS'
  // xz nearly vanishes; along x (dz ~ 0) it is twice the symmetric part.
  for (int axis : {0, 2}) {
    const PairXz sym = pair_xz(axis, false), uns = pair_xz(axis, true);
    ASSERT_GT(std::abs(sym.antisym), 1e-9) << "axis " << axis;
    EXPECT_NEAR(total(uns.by_term) - total(sym.by_term), sym.antisym, 1e-12 * std::abs(total(sym.by_term)))
        << "axis " << axis;
    EXPECT_EQ(uns.by_term[CONTACT], sym.by_term[CONTACT]);  // normal forces lie along dr
    for (int t : {FRICTION, LUBRICATION}) {
      ASSERT_GT(std::abs(sym.by_term[t]), 1e-9) << kTermNames[t];
      if (axis == 2) {
        EXPECT_LT(std::abs(uns.by_term[t]), 1e-3 * std::abs(sym.by_term[t])) << kTermNames[t];
      }
      if (axis == 0) {
        EXPECT_NEAR(uns.by_term[t], 2 * sym.by_term[t], 1e-3 * std::abs(sym.by_term[t])) << kTermNames[t];
      }
    }
  }
}

namespace {

struct NoisyPair {
  Physics ph;
  Particles p;
  Box box;
  PairList list;
};

// Two spheres at rest at gap 0.05, either across the x face of the box or inside it.
NoisyPair noisy_pair(bool across, bool gaussian) {
  Scene s = bare_scene();
  s.lubrication.enabled = true;
  s.drag.eta0 = 1.0;
  s.thermal.kT = 1.0;
  s.thermal.lubrication_noise = true;
  s.thermal.noise = gaussian ? "gaussian" : "uniform";
  s.validation.boundary_noise = true;
  NoisyPair u{make_physics(s), {}, {}, {}};
  const double L = 6.0;
  u.box.set_lengths(L, L, L);
  u.p.resize(2);
  const double x0 = across ? 0.3 : 2.0;
  const double xs[2] = {x0, across ? x0 - 1.05 + L : x0 + 1.05};
  for (int i = 0; i < 2; ++i) {
    u.p.x[i] = xs[i], u.p.y[i] = 3.0, u.p.z[i] = 3.0;
    u.p.vx[i] = u.p.vy[i] = u.p.vz[i] = u.p.wx[i] = u.p.wy[i] = u.p.wz[i] = 0.0;
  }
  PairListBuilder builder;
  builder.rebuild(u.p, u.box, u.ph.cutoff + u.ph.skin, 0.0, u.list);
  return u;
}

}  // namespace

TEST(ValidationSwitches, BoundaryNoiseIsIndependentAcrossAFaceOnly) {
  for (bool gaussian : {false, true}) {
    NoisyPair in = noisy_pair(false, gaussian), out = noisy_pair(true, gaussian);
    PairForces fin(in.ph, 1), fout(out.ph, 1);
    const BoundaryNoise bin(in.ph, 1), bout(out.ph, 1);
    const int K = 4000;
    double fi2 = 0, fj2 = 0, fij = 0;
    const int first = out.list.row[1] > out.list.row[0] ? 0 : 1;  // the pair's row: it keeps its draw
    const int second = 1 - first;
    for (int step = 1; step <= K; ++step) {
      fin.compute(in.p, in.box, in.list, step, 0.0, false);
      EXPECT_EQ(bin.apply(in.p, in.box, in.list, step), 0);
      // Inside the box the pair's noise stays equal and opposite, to the bit.
      ASSERT_EQ(in.p.fx[0], -in.p.fx[1]);
      ASSERT_EQ(in.p.fz[0], -in.p.fz[1]);
      fout.compute(out.p, out.box, out.list, step, 0.0, false);
      const double before = out.p.fx[first];
      ASSERT_EQ(bout.apply(out.p, out.box, out.list, step), 1);
      ASSERT_EQ(out.p.fx[first], before);
      // If the pass's draw on j were not rebuilt exactly, what is left of it would correlate j's
      // force with i's below.
      const double fi[3] = {out.p.fx[first], out.p.fy[first], out.p.fz[first]};
      const double fj[3] = {out.p.fx[second], out.p.fy[second], out.p.fz[second]};
      for (int c = 0; c < 3; ++c) fi2 += fi[c] * fi[c], fj2 += fj[c] * fj[c], fij += fi[c] * fj[c];
    }
    // Independent draws of one amplitude: <Fi.Fj> = 0 and <Fj^2> = <Fi^2> (equal and opposite would
    // give a correlation of -1). The correlation of K independent products has a standard error of
    // about 1/sqrt(K) (0.016): 4 of them is the band; the variance ratio's error is about
    // sqrt(2/K) per sphere (0.022 each, 0.032 for the ratio): 4 of them.
    const double corr = fij / std::sqrt(fi2 * fj2);
    EXPECT_LT(std::abs(corr), 4 / std::sqrt(double(K))) << (gaussian ? "gaussian" : "uniform");
    EXPECT_NEAR(fj2 / fi2, 1.0, 4 * std::sqrt(4.0 / K)) << (gaussian ? "gaussian" : "uniform");
  }
}

namespace {

// LAMMPS' lubricate for one pair on the shear flow (v = rate z x, w = Omega), transcribed from
// pair_lubricate.cpp compute() with flaglog 1: the surface velocities at the points xl = a n from
// each centre, less the imposed strain there (- Ef.xl, with w - Omega for the spins), and the
// resistances at h_sep = max(r - 2a, cut_inner - 2a) / a. Written from j's side (thicken's du):
//   du = 2 a E.n = a rate (nz, 0, nx), where model.md's relative surface velocity carries the flow
//   between the centres: du = rate ((r - a) nz, 0, a nx) (test_stress_lubrication.cpp).
// clamp / at_contact_points: which of LAMMPS' two conventions to use; the rest is model.md's.
Stress pair_lubrication_stress(double nx, double nz, double r, double rate, bool clamp, bool at_contact_points) {
  constexpr double a = 0.5, delta = 1e-3, eta0 = 1.0, L = 8.0;
  const double g = (r - 2 * a) / a;
  const double xi = clamp ? std::max(g, delta) : std::max(g, 0.0) + delta;
  const double a_sq = 6 * M_PI * eta0 * a * (1.0 / 4.0 / xi + 9.0 / 40.0 * std::log(1.0 / xi));
  const double a_sh = 6 * M_PI * eta0 * a * (1.0 / 6.0 * std::log(1.0 / xi));
  const double carried = at_contact_points ? 2 * a : r;  // the distance the flow is taken across
  const double du[3] = {rate * (carried - a) * nz, 0.0, rate * a * nx};
  const double n[3] = {nx, 0.0, nz};
  const double vn = du[0] * n[0] + du[2] * n[2];
  double F[3];
  for (int c = 0; c < 3; ++c) F[c] = a_sq * vn * n[c] + a_sh * (du[c] - vn * n[c]);
  const double V = L * L * L;
  Stress s{};
  s[XX] = r * n[0] * F[0] / V;
  s[ZZ] = r * n[2] * F[2] / V;
  s[XZ] = r * (n[0] * F[2] + n[2] * F[0]) / 2 / V;
  return s;
}

Stress thicken_pair_lubrication(double nx, double nz, double r, double rate, bool clamp, bool at_contact_points,
                                bool across) {
  Scene s = bare_scene();
  s.flow.rate = rate;
  s.drag.eta0 = 1.0;
  s.lubrication.enabled = true;
  s.lubrication.squeeze_log = true;  // LAMMPS' (9/40) log(1/xi) with its log terms
  s.contact.mu = 0.0;
  s.validation.gap_clamp = clamp;
  s.validation.contact_point_flow = at_contact_points;
  const double L = 8.0, zi = across ? (nz > 0 ? L - 0.3 : 0.3) : 3.0;
  const double xi[3] = {3.0, 4.0, zi}, xj[3] = {3.0 + r * nx, 4.0, zi + r * nz};
  InitialState st = two_particles(L, xi, xj);
  st.strain = across ? 0.37 : 0.0;  // across the top: the pair meets through the LE boundary
  Simulation sim(s, st);
  StressByTerm out;
  sim.refresh(true, &out);
  return out.term[LUBRICATION];
}

}  // namespace

TEST(ValidationSwitches, GapClampAndContactPointFlowGiveLammpsPairForce) {
  // Each switch alone and both together against the transcription above, at a gap below delta
  // (where the clamp moves the squeeze coefficient by (g + delta) / delta = 1.4), two ordinary gaps,
  // and in contact (where the two gap conventions agree). Off, the pass is model.md's formula.
  const double s2 = 1 / std::sqrt(2.0), rate = 3.0;
  const double dirs[][2] = {{0.6, 0.8}, {s2, -s2}};
  for (const auto& d : dirs)
    for (double r : {0.998, 1.0002, 1.02, 1.2})
      for (bool across : {false, true})
        for (int sw = 0; sw < 4; ++sw) {
          const bool clamp = sw & 1, cpf = sw & 2;
          const Stress got = thicken_pair_lubrication(d[0], d[1], r, rate, clamp, cpf, across);
          const Stress want = pair_lubrication_stress(d[0], d[1], r, rate, clamp, cpf);
          const double scale = std::abs(want[XX]) + std::abs(want[XZ]) + std::abs(want[ZZ]);
          for (int c : {XX, ZZ, XZ})
            EXPECT_NEAR(got[c], want[c], 1e-12 * scale)
                << "n = (" << d[0] << ", 0, " << d[1] << "), r = " << r << ", clamp " << clamp
                << ", contact-point flow " << cpf << ", across " << across << ", component " << c;
        }
  // The cases exercise each switch: the clamp below delta, the flow at a finite gap; in contact the
  // clamp changes nothing.
  const auto xz = [&](double r, bool clamp, bool cpf) {
    return pair_lubrication_stress(0.6, 0.8, r, rate, clamp, cpf)[XZ];
  };
  EXPECT_GT(xz(1.0002, true, false) / xz(1.0002, false, false), 1.2);
  EXPECT_GT(std::abs(xz(1.2, false, true) / xz(1.2, false, false) - 1), 0.05);
  EXPECT_EQ(xz(0.998, true, false), xz(0.998, false, false));
}
