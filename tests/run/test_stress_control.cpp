// Stress-controlled shear (flow.stress, run/stress_control.hpp, docs/numerics.md): a run at the mean
// stress of a rate-controlled run returns that rate within the errors; a stiff scene with a short
// relaxation time stays stable and holds the imposed stress on average; the strain (and so the
// Lees-Edwards offset) integrates the rate.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "io/scene.hpp"
#include "run/averages.hpp"
#include "run/initial_state.hpp"
#include "run/run.hpp"
#include "run/stress_control.hpp"
#include "tests/apps/run_thicken.hpp"

namespace thicken {
namespace {

namespace fs = std::filesystem;

// A soft, cheap Brownian suspension below any jump: contacts with an absolute stiffness (k0 rate
// would follow the response), a wide regularisation so that the squeeze does not bound dt.
std::string scene_text(const std::string& flow, double k, double phi, double time) {
  return "[system]\nN = 200\nphi = " + std::to_string(phi) + "\nseed = 5\n[flow]\n" + flow +
         "\n[contact]\nk = " + std::to_string(k) +
         "\nmu = 0.5\n[lubrication]\ndelta = 0.02\n[run]\nstrain = " + std::to_string(time) +
         "\nstrain_min = 2\n[output]\nsample_every = 0.02\n[analysis]\nenabled = false\n";
}

Scene load(const std::string& name, const std::string& text) {
  const fs::path p = testing::scratch_path("thicken-test-stress-control", name + ".toml");
  std::ofstream(p) << text;
  return io::load_scene(p.string());
}

struct Result {
  analysis::MeanEstimate sigma;
  run::ControlledFlow flow;
  double min_rate = INFINITY, max_rate = 0, strain = 0, integrated = 0;
};

Result run_scene(const Scene& scene) {
  Simulation sim(scene, run::make_initial_state(scene));
  run::Run r(sim, run::make_cadence(scene, sim.physics()), scene.run.strain_min);
  r.advance();
  EXPECT_FALSE(r.failed()) << r.failure();
  const run::Series& ser = r.series();
  Result out;
  out.sigma = run::estimate(ser, ser.sxz);
  if (sim.physics().stress_controlled()) out.flow = run::controlled_flow(ser, sim.physics());
  for (const double v : ser.late(ser.rate))
    out.min_rate = std::min(out.min_rate, v), out.max_rate = std::max(out.max_rate, v);
  // The strain at the end against the rate summed over the samples (constant within each).
  double t0 = 0;
  for (std::size_t i = 0; i < ser.size(); ++i) out.integrated += ser.rate[i] * (ser.time[i] - t0), t0 = ser.time[i];
  out.integrated += sim.physics().rate * (sim.time() - t0);  // the steps after the last sample
  out.strain = sim.strain();
  return out;
}

}  // namespace

TEST(StressControl, TheMeanStressOfARateRunGivesBackItsRate) {
  constexpr double kRate = 1.0, kTime = 22.0;
  const Result fixed = run_scene(load("rate", scene_text("rate = 1.0", 1e4, 0.45, kTime)));
  ASSERT_GT(fixed.sigma.n, 0);
  ASSERT_GT(fixed.sigma.mean, 0);
  const Result controlled = run_scene(load(
      "stress", scene_text("stress = " + std::to_string(fixed.sigma.mean) + "\nstress_tau = 1.0", 1e4, 0.45, kTime)));
  ASSERT_GT(controlled.flow.rate.n, 0);
  // The stress's error moves the rate that carries it by (error / sigma) / n, n = d ln sigma / d ln
  // rate: at most 1 here and not below 0.5 (mild thinning), so 0.5 is the cautious value.
  const double from_sigma = kRate * fixed.sigma.error / fixed.sigma.mean / 0.5;
  const double tolerance = 3 * std::hypot(controlled.flow.rate.error, from_sigma);
  EXPECT_LT(tolerance, 0.2 * kRate) << "the check means something only if the errors are small";
  EXPECT_NEAR(controlled.flow.rate.mean, kRate, tolerance)
      << "sigma " << fixed.sigma.mean << " +- " << fixed.sigma.error << ", rate " << controlled.flow.rate.mean << " +- "
      << controlled.flow.rate.error;
  // The viscosities agree likewise, and the controller held the stress.
  EXPECT_NEAR(controlled.flow.eta_r, fixed.sigma.mean / kRate, 3 * tolerance * fixed.sigma.mean / kRate);
  EXPECT_NEAR(controlled.sigma.mean, fixed.sigma.mean, 3 * std::hypot(controlled.sigma.error, fixed.sigma.error));
  EXPECT_NEAR(controlled.strain, controlled.integrated, 1e-9 * controlled.strain);
  std::printf("rate control: sigma_xz %.5g +- %.2g at rate %g; stress control: rate %.5g +- %.2g, eta_r %.5g +- %.2g\n",
              fixed.sigma.mean, fixed.sigma.error, kRate, controlled.flow.rate.mean, controlled.flow.rate.error,
              controlled.flow.eta_r, controlled.flow.eta_r_error);
}

TEST(StressControl, StiffContactsAndAShortTauStayStable) {
  // Denser and a hundred times stiffer, the rate relaxing within 0.1 tau0 (one inertial time
  // m / zeta = 0.106): the controller must neither oscillate nor run away.
  const Result r = run_scene(load("stiff", scene_text("stress = 60.0\nstress_tau = 0.1", 1e6, 0.52, 6.0)));
  ASSERT_GT(r.flow.rate.n, 0);
  EXPECT_GT(r.min_rate, 0.0);
  EXPECT_TRUE(std::isfinite(r.max_rate));
  EXPECT_LT(r.max_rate / r.min_rate, 4.0) << "rate from " << r.min_rate << " to " << r.max_rate;
  EXPECT_NEAR(r.sigma.mean, 60.0, std::max(3 * r.sigma.error, 0.05 * 60.0));
  EXPECT_NEAR(r.strain, r.integrated, 1e-9 * r.strain);
  std::printf("stiff: rate %.5g +- %.2g (from %.4g to %.4g), sigma_xz %.5g +- %.2g\n", r.flow.rate.mean,
              r.flow.rate.error, r.min_rate, r.max_rate, r.sigma.mean, r.sigma.error);
}

TEST(StressControl, NextRateRelaxesTowardsTheTargetAndIsBounded) {
  EXPECT_EQ(run::next_rate(2.0, 10.0, 10.0, 0.01, 1.0), 2.0);
  EXPECT_GT(run::next_rate(2.0, 5.0, 10.0, 0.01, 1.0), 2.0);   // too little stress: faster
  EXPECT_LT(run::next_rate(2.0, 20.0, 10.0, 0.01, 1.0), 2.0);  // too much: slower
  EXPECT_DOUBLE_EQ(run::next_rate(2.0, 1e9, 10.0, 1.0, 1e-3), 2.0 * std::exp(-run::kMaxLogRateStep));
}

}  // namespace thicken
