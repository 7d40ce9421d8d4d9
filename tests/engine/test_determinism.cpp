// Bitwise identical trajectories with 1 and 2 OpenMP threads (fixed-order sums, counter-based noise).
#include <gtest/gtest.h>
#include <omp.h>

#include <cstring>
#include <string>

#include "helpers.hpp"

using namespace thicken;
using namespace thicken::testing;

namespace {
std::vector<double> run_with_threads(int threads, const char* type = "verlet", int steps = 300, int n_side = 14,
                                     double skin = 0.15, const char* dissipation = "explicit") {
  omp_set_num_threads(threads);
  Scene s;  // every term on: friction, lubrication, drag, Brownian noise on drag and lubrication
  s.flow.rate = 5.0;
  s.contact.k0 = 1e5;
  s.thermal.lubrication_noise = true;
  s.integrator.type = type;
  s.integrator.dt = 2e-5;
  s.integrator.skin = skin;
  s.integrator.pair_dissipation = dissipation;
  s.contact.damping_ratio = std::string(dissipation) == "exact" ? 1.0 : 0.0;  // its dashpot in D too
  // 2744 particles by default: well above the serial threshold
  InitialState st = jittered_lattice(n_side, 0.56, 0.1, 11);
  Simulation sim(s, st);
  StressByTerm stress;
  for (int k = 0; k < steps; ++k) sim.step(k % 10 == 0, &stress);
  std::vector<double> out, v, w;
  sim.state_in_tag_order(out, 0);
  sim.state_in_tag_order(v, 1);
  sim.state_in_tag_order(w, 2);
  out.insert(out.end(), v.begin(), v.end());
  out.insert(out.end(), w.begin(), w.end());
  for (const auto& t : stress.term) out.insert(out.end(), t.begin(), t.end());
  EXPECT_GT(sim.pairs().builds, 1);  // the list was rebuilt (and particles re-sorted) on the way
  return out;
}

// Runs with `threads` and with one thread give the same bits.
void expect_same_bits_as_one_thread(int threads, const char* dissipation = "explicit") {
  const auto a = run_with_threads(1, "verlet", 300, 14, 0.15, dissipation);
  const auto b = run_with_threads(threads, "verlet", 300, 14, 0.15, dissipation);
  omp_set_num_threads(omp_get_num_procs());
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0) << threads << " threads, " << dissipation;
}
}  // namespace

TEST(Determinism, OneAndTwoThreadsGiveBitwiseEqualResults) { expect_same_bits_as_one_thread(2); }

TEST(Determinism, ThreeThreadsWithUnevenMeasuredSpeedsGiveTheSameBits) {
  // Three threads on two cores: one of them is descheduled at times, so the measured speeds and the
  // chunk ranges (work_split.hpp) move from step to step; what a chunk computes must not.
  expect_same_bits_as_one_thread(3);
}

TEST(Determinism, ExactPairDissipationGivesTheSameBitsWithOneTwoAndThreeThreads) {
  // The sub-step's colours come from the list alone; a colour's pairs share no particle.
  expect_same_bits_as_one_thread(2, "exact");
  expect_same_bits_as_one_thread(3, "exact");
}

TEST(Determinism, ImplicitAndOverdampedAreBitwiseEqualWithOneAndTwoThreads) {
  // The sparse solves too: row-parallel products and serial dot products in Eigen's CG.
  for (const char* type : {"implicit", "overdamped"}) {
    // 729 particles (above the serial threshold) and a thin skin, so that the list is rebuilt.
    const int steps = std::string(type) == "implicit" ? 60 : 20;
    const auto a = run_with_threads(1, type, steps, 9, 0.01);
    const auto b = run_with_threads(2, type, steps, 9, 0.01);
    omp_set_num_threads(omp_get_num_procs());
    ASSERT_EQ(a.size(), b.size());
    EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0) << type;
  }
}
