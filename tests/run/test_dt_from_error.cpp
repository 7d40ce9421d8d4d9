// integrator.dt_error (run/dt_from_error.hpp, docs/numerics.md "Time step from its error"): no rung
// above the stability bound, a rung with a measured bias rejected, a soft scene's dt_auto x 2
// accepted, and the same choice, bit for bit, with 1, 2 and 3 threads.
#include <gtest/gtest.h>

#include <omp.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "engine/physics.hpp"
#include "io/scene.hpp"
#include "run/dt_from_error.hpp"
#include "run/initial_state.hpp"
#include "tests/apps/run_thicken.hpp"

namespace thicken {
namespace {

namespace fs = std::filesystem;

// N = 300 at phi 0.56 with the pair noise, a short shadow; `sets` change it.
Scene small_scene(const std::vector<std::string>& sets) {
  const fs::path p = testing::scratch_path("thicken-test-dt-from-error", "small.toml");
  std::ofstream(p) << "[system]\nN = 300\nphi = 0.56\nseed = 2\n[flow]\nrate = 20.0\n[contact]\nk0 = 1e7\n"
                   << "[integrator]\ndt_error = 0.25\ndt_settle = 0.3\ndt_window = 0.2\n"
                   << "[run]\nstrain = 2.0\nstrain_min = 0.5\n[analysis]\nenabled = false\n";
  return io::load_scene(p.string(), sets);
}

io::DtChoice choose(const Scene& s) { return run::choose_time_step(s, run::make_initial_state(s)); }

TEST(DtFromError, TheStabilityBoundIsTheSpringsOrTheDissipationCap) {
  // Without lubrication: omega^2 = 6 (k/mu_m + k_t/mu_t) with mu_m = m/2, mu_t = m/7 and k_t = k, so
  // 2/omega = 2/sqrt(54 k), 6.55 dt_auto at the default safety.
  const Physics dry = make_physics(small_scene({"lubrication.enabled=false", "contact.k0=1e5", "flow.rate=5"}));
  EXPECT_DOUBLE_EQ(stable_time_step(dry), 2 / std::sqrt(54 * 5e5));
  EXPECT_NEAR(stable_time_step(dry) / dry.dt, 6.549, 0.001);
  // With lubrication at delta 1e-3: the dashpot cap, half of 2 mu_m / (10 C0), C0 = 2356.19.
  const Physics wet = make_physics(small_scene({"contact.k0=1e5", "flow.rate=5"}));
  EXPECT_NEAR(stable_time_step(wet), 0.5 / (10 * 6 * M_PI * 0.5 / 4 / 1e-3), 1e-15);
  // Exact pair dissipation lifts the dashpot cap: its shear modes' cap (1.3e-3) is far above the springs'.
  const Physics exact =
      make_physics(small_scene({"contact.k0=1e5", "flow.rate=5", "integrator.pair_dissipation=\"exact\""}));
  EXPECT_DOUBLE_EQ(stable_time_step(exact), 2 / std::sqrt(54 * 5e5));
}

TEST(DtFromError, DtAutoAtTheBoundMeasuresNothing) {
  // Soft contacts with delta 1e-3: the dashpot cap is dt_auto itself, so no rung is above it.
  const Scene s = small_scene({"contact.k0=1e5", "flow.rate=5"});
  const io::DtChoice c = choose(s);
  EXPECT_EQ(c.dt, c.dt_auto);
  EXPECT_EQ(c.dt_auto, c.dt_stable);
  EXPECT_TRUE(c.candidates.empty());
  EXPECT_EQ(c.particle_steps, 0);
  EXPECT_NE(c.status.find("less than 1.25 dt_auto"), std::string::npos) << c.status;
}

TEST(DtFromError, NoRungIsAboveTheStabilityBound) {
  // delta 0.008 puts the dashpot cap at 2.9 dt_auto: x 4 is measured at the cap, x 2 as it is.
  const Scene s = small_scene({"contact.k0=1e5", "flow.rate=5", "lubrication.delta=0.008"});
  const io::DtChoice c = choose(s);
  ASSERT_EQ(c.candidates.size(), 2u) << c.status;
  EXPECT_NEAR(c.dt_stable / c.dt_auto, 2.88, 0.01);
  EXPECT_EQ(c.candidates[0].dt, c.dt_stable);
  EXPECT_EQ(c.candidates[1].dt, 2 * c.dt_auto);
  EXPECT_LE(c.dt, c.dt_stable);
  EXPECT_GT(c.particle_steps, 0);
}

TEST(DtFromError, ARungWithAMeasuredBiasIsRejected) {
  // Frictionless stiff contacts at rate 20 (k = 2e8) and safety 0.1: the top rung is at the springs'
  // bound, 2.6 dt_auto, where a collision takes 4 steps; its eta_r is measurably high.
  const Scene s =
      small_scene({"contact.mu=0", "integrator.safety=0.1", "lubrication.delta=0.05", "run.target_error=0.05"});
  const io::DtChoice c = choose(s);
  ASSERT_EQ(c.candidates.size(), 2u) << c.status;
  const io::DtCandidate& top = c.candidates[0];
  EXPECT_EQ(top.dt, c.dt_stable);
  EXPECT_FALSE(top.accepted) << top.verdict;
  EXPECT_GT(top.eta_r_bias, 3 * top.eta_r_bias_error);  // a bias, not the noise of the pairs
  EXPECT_GT(top.eta_r_bias, c.eta_r_tolerance);         // and above the tolerance by itself
  EXPECT_EQ(c.dt, c.dt_auto) << c.status;
  EXPECT_NE(c.status.find("no rung within tolerance"), std::string::npos) << c.status;
  // With run.target_error the tolerance of eta_r is dt_error x target x eta_r.
  EXPECT_NEAR(c.eta_r_tolerance, 0.25 * 0.05 * c.eta_r, 1e-12 * c.eta_r);
}

TEST(DtFromError, ASoftSceneTakesTwiceDtAuto) {
  // k = 1e4 at rate 1 without lubrication: a collision spans 380 steps of dt_auto.
  const Scene s = small_scene({"flow.rate=1", "contact.k0=1e4", "lubrication.enabled=false", "run.target_error=0.05"});
  const io::DtChoice c = choose(s);
  ASSERT_EQ(c.candidates.size(), 2u) << c.status;
  const io::DtCandidate& x2 = c.candidates[1];
  EXPECT_EQ(x2.dt, 2 * c.dt_auto);
  EXPECT_TRUE(x2.accepted) << x2.verdict;
  EXPECT_LT(std::abs(x2.eta_r_bias) + 2.262 * x2.eta_r_bias_error, 0.5 * c.eta_r_tolerance);
  EXPECT_GE(c.dt, 2 * c.dt_auto) << c.status;
}

// Every figure of the choice but its wall time.
std::vector<double> numbers(const io::DtChoice& c) {
  std::vector<double> v = {c.dt,
                           c.factor,
                           c.dt_auto,
                           c.dt_stable,
                           c.eta_r,
                           c.contacts,
                           c.eta_r_expected_error,
                           c.contacts_expected_error,
                           c.eta_r_tolerance,
                           c.contacts_tolerance,
                           double(c.particle_steps)};
  for (const auto& d : c.candidates)
    v.insert(v.end(),
             {d.dt, d.eta_r_bias, d.eta_r_bias_error, d.contacts_bias, d.contacts_bias_error, double(d.accepted)});
  return v;
}

TEST(DtFromError, TheChoiceIsTheSameWithOneTwoAndThreeThreads) {
  // 700 particles: above the engine's serial threshold (512).
  const Scene s = small_scene({"system.N=700", "contact.k0=1e5", "flow.rate=5", "lubrication.delta=0.008",
                               "integrator.dt_settle=0.1", "integrator.dt_window=0.1"});
  const InitialState init = run::make_initial_state(s);
  std::vector<std::vector<double>> runs;
  for (const int t : {1, 2, 3}) {
    omp_set_num_threads(t);
    runs.push_back(numbers(run::choose_time_step(s, init)));
  }
  omp_set_num_threads(omp_get_num_procs());
  EXPECT_EQ(runs[0], runs[1]);
  EXPECT_EQ(runs[0], runs[2]);
}

}  // namespace
}  // namespace thicken
