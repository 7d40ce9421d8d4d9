// The force pass's prologue (PassPrologue, the fused Verlet step of fused_step.hpp): it runs on every
// thread over exactly the chunks that thread then computes, it can stop the pass without touching
// the forces, and letting the pass go gives the same bits as a pass without it.
#include <gtest/gtest.h>
#include <omp.h>

#include <cstring>
#include <random>
#include <span>
#include <stdexcept>
#include <vector>

#include "engine/pair_forces.hpp"
#include "engine/pair_list.hpp"
#include "helpers.hpp"

using namespace thicken;
using namespace thicken::testing;

namespace {

// Counts how often each chunk was handed to run(); go() answers as told.
class CountingPrologue final : public PassPrologue {
 public:
  CountingPrologue(std::int64_t nchunks, bool go) : runs_(nchunks, 0), go_(go) {}
  void run(int, std::int64_t c_begin, std::int64_t c_end) override {
    for (std::int64_t c = c_begin; c < c_end; ++c) ++runs_[c];  // threads get disjoint ranges
  }
  bool go() const override { return go_; }
  const std::vector<int>& runs() const { return runs_; }

 private:
  std::vector<int> runs_;
  bool go_;
};

struct ShearedState {
  Physics ph;
  Particles p;
  Box box;
  PairList list;
};

ShearedState sheared_state() {
  Scene s = bare_scene();
  s.flow.rate = 2.0;
  s.contact.enabled = true;
  s.contact.k0 = 1e3;
  s.lubrication.enabled = true;
  s.drag.eta0 = 1.0;
  s.thermal.kT = 1.0;
  s.thermal.lubrication_noise = true;
  ShearedState u{make_physics(s), {}, {}, {}};
  const InitialState st = jittered_lattice(10, 0.56, 0.12, 4);  // 1000 particles: the pass runs in parallel
  u.p.resize(st.x.size());
  u.box.set_lengths(st.L[0], st.L[1], st.L[2]);
  u.box.rate = 2.0;
  u.box.set_strain(0.31);
  std::mt19937_64 rng(9);
  std::normal_distribution<double> g;
  for (std::size_t i = 0; i < u.p.size(); ++i) {
    u.p.x[i] = st.x[i], u.p.y[i] = st.y[i], u.p.z[i] = st.z[i];
    u.p.vx[i] = 2.0 * u.p.z[i] + g(rng), u.p.vy[i] = g(rng), u.p.vz[i] = g(rng);
    u.p.wx[i] = g(rng), u.p.wy[i] = 1.0 + g(rng), u.p.wz[i] = g(rng);
  }
  PairListBuilder builder;
  builder.rebuild(u.p, u.box, u.ph.cutoff + u.ph.skin, 0.31, u.list);
  return u;
}

std::int64_t chunks_of(const Particles& p) {
  return (static_cast<std::int64_t>(p.size()) + kChunkRows - 1) / kChunkRows;
}

bool same_bits(std::span<const double> a, std::span<const double> b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

}  // namespace

TEST(FusedStep, PrologueCoversEveryChunkOnceAndAStoppedPassLeavesTheForces) {
  for (int threads : {1, 2, 3}) {
    omp_set_num_threads(threads);
    ShearedState u = sheared_state();
    PairForces forces(u.ph, 1);
    for (auto* f : {&u.p.fx, &u.p.fy, &u.p.fz, &u.p.tx, &u.p.ty, &u.p.tz}) f->assign(u.p.size(), 7.0);
    const HugePageVector<double> spring = u.list.hx;
    CountingPrologue stop(chunks_of(u.p), false);
    const PairForceResult r = forces.compute(u.p, u.box, u.list, 3, 1e-4, true, true, &stop);
    EXPECT_FALSE(r.computed);
    for (std::int64_t c = 0; c < chunks_of(u.p); ++c)
      ASSERT_EQ(stop.runs()[c], 1) << "chunk " << c << ", " << threads << " threads";
    for (auto* f : {&u.p.fx, &u.p.fy, &u.p.fz, &u.p.tx, &u.p.ty, &u.p.tz})
      for (double v : *f) ASSERT_EQ(v, 7.0) << threads << " threads";
    EXPECT_TRUE(same_bits(u.list.hx, spring));
  }
  omp_set_num_threads(omp_get_num_procs());
}

TEST(FusedStep, PassAfterAProloguePassingOnGivesTheSameBitsAsAPassAlone) {
  for (int threads : {1, 2, 3}) {
    omp_set_num_threads(threads);
    ShearedState a = sheared_state(), b = sheared_state();
    PairForces fa(a.ph, 1), fb(b.ph, 1);
    CountingPrologue go(chunks_of(b.p), true);
    // Two passes each, so that the second runs on the speeds the first one measured.
    for (std::uint64_t step = 1; step <= 2; ++step) {
      const PairForceResult ra = fa.compute(a.p, a.box, a.list, step, 1e-4, true);
      const PairForceResult rb = fb.compute(b.p, b.box, b.list, step, 1e-4, true, true, &go);
      EXPECT_TRUE(rb.computed);
      EXPECT_GT(ra.contacts, 50);
      EXPECT_EQ(ra.contacts, rb.contacts);
      for (int t = 0; t < KINETIC; ++t)
        for (int c = 0; c < 6; ++c) EXPECT_EQ(ra.virial.term[t][c], rb.virial.term[t][c]);
    }
    for (int c = 0; c < chunks_of(b.p); ++c) EXPECT_EQ(go.runs()[c], 2);
    EXPECT_TRUE(same_bits(a.p.fx, b.p.fx) && same_bits(a.p.fy, b.p.fy) && same_bits(a.p.fz, b.p.fz)) << threads;
    EXPECT_TRUE(same_bits(a.p.tx, b.p.tx) && same_bits(a.p.ty, b.p.ty) && same_bits(a.p.tz, b.p.tz)) << threads;
    EXPECT_TRUE(same_bits(a.list.hx, b.list.hx) && same_bits(a.list.hz, b.list.hz)) << threads;
  }
  omp_set_num_threads(omp_get_num_procs());
}

TEST(FusedStep, PairNoiseOnAListWithoutNoiseKeysIsALogicError) {
  // A list built without the noise keys (a scene without pair noise) must not feed a noisy pass.
  ShearedState u = sheared_state();
  PairListBuilder(false).rebuild(u.p, u.box, u.ph.cutoff + u.ph.skin, 0.31, u.list);
  EXPECT_TRUE(u.list.noise_key.empty());
  PairForces forces(u.ph, 1);
  EXPECT_THROW(forces.compute(u.p, u.box, u.list, 3, 1e-4, false), std::logic_error);
  EXPECT_NO_THROW(forces.compute(u.p, u.box, u.list, 3, 1e-4, false, /*noise=*/false));
}
