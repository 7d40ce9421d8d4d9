// Per-particle stresses of a trajectory frame (Simulation::particle_virials): their sum over the
// particles is the step's pair stress times the volume, for every term together; asking for them
// changes nothing of the dynamics; and they are the same bits for 1 and 2 threads.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstring>

#include "helpers.hpp"

using namespace thicken;
using namespace thicken::testing;

namespace {
Scene dense_sheared_scene() {
  Scene s;  // every pair term on: contact, friction, lubrication, its pair noise
  s.flow.rate = 5.0;
  s.contact.k0 = 1e5;
  s.thermal.lubrication_noise = true;
  s.integrator.dt = 2e-5;
  return s;
}

struct Frame {
  std::vector<double> virials, positions;
  StressByTerm stress;
  double volume = 0;
};

// 200 steps, then one step with its stress and (if asked) the per-particle virials.
Frame run(int threads, bool ask) {
  omp_set_num_threads(threads);
  Simulation sim(dense_sheared_scene(), jittered_lattice(14, 0.56, 0.1, 5));
  for (int k = 0; k < 200; ++k) sim.step(false);
  Frame f;
  if (ask) sim.request_particle_virials();
  sim.step(true, &f.stress);
  EXPECT_EQ(sim.particle_virials(f.virials), ask);
  sim.state_in_tag_order(f.positions, 0);
  f.volume = sim.box().volume();
  omp_set_num_threads(omp_get_num_procs());
  return f;
}
}  // namespace

TEST(ParticleVirials, SumOverParticlesIsThePairStressTimesTheVolume) {
  const Frame f = run(2, true);
  const std::size_t n = f.virials.size() / 6;
  ASSERT_EQ(n, 14u * 14u * 14u);
  for (int c = 0; c < 6; ++c) {
    double sum = 0, scale = 0, pair = 0;
    for (std::size_t i = 0; i < n; ++i) sum += f.virials[6 * i + c], scale += std::abs(f.virials[6 * i + c]);
    for (int t = 0; t < KINETIC; ++t) pair += f.stress.term[t][c] * f.volume;
    // The same products summed in another order: rounding of order 1e-15 of the sum of magnitudes.
    EXPECT_NEAR(sum, pair, 1e-12 * scale) << "component " << c;
  }
  double contact_xz = 0;
  for (std::size_t i = 0; i < n; ++i) contact_xz += std::abs(f.virials[6 * i + XZ]);
  EXPECT_GT(contact_xz, 0.0);  // a dense sheared suspension: the frame has stresses at all
}

TEST(ParticleVirials, AskingForThemLeavesTheTrajectoryBitwiseUnchanged) {
  const Frame with = run(2, true), without = run(2, false);
  ASSERT_EQ(with.positions.size(), without.positions.size());
  EXPECT_EQ(std::memcmp(with.positions.data(), without.positions.data(), with.positions.size() * sizeof(double)), 0);
}

TEST(ParticleVirials, OneAndTwoThreadsGiveTheSameBits) {
  const Frame a = run(1, true), b = run(2, true);
  ASSERT_EQ(a.virials.size(), b.virials.size());
  EXPECT_EQ(std::memcmp(a.virials.data(), b.virials.data(), a.virials.size() * sizeof(double)), 0);
}

TEST(ParticleVirials, ARequestWaitsForAStressPassAndLastsOnePass) {
  Simulation sim(dense_sheared_scene(), jittered_lattice(8, 0.56, 0.1, 5));
  std::vector<double> w;
  sim.request_particle_virials();
  sim.step(false);  // no stress computed: nothing recorded, the request kept
  EXPECT_FALSE(sim.particle_virials(w));
  sim.step(true);
  EXPECT_TRUE(sim.particle_virials(w));
  sim.step(true);  // a later pass: the record was that of the pass before
  EXPECT_FALSE(sim.particle_virials(w));
}
