// thicken summary over a strain window of a run's /timeseries (--strain-min, --strain-max;
// io/window_figures.hpp) and a run's position RMS from a reference run (--reference;
// analysis/position_rms.hpp), on short runs of one start at two time steps.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "analysis/mean_error.hpp"
#include "analysis/position_rms.hpp"
#include "io/h5.hpp"
#include "io/trajectory.hpp"
#include "json_field.hpp"
#include "run_thicken.hpp"

namespace thicken {
namespace {

namespace fs = std::filesystem;
using testing::json_field;
using testing::sh;

fs::path tmp(const std::string& name) { return testing::scratch_path("thicken-test-summary-window", name); }

// 200 particles at phi 0.5 to strain 0.1 (run.strain_min 0.05), frames every 0.01 strain (every
// 0.002 time at rate 5: a whole number of steps at both time steps used), into tmp(name).
std::string run(const std::string& name, double dt) {
  const fs::path scene = tmp(name + ".toml"), out = tmp(name);
  std::ofstream(scene) << "[system]\nN = 200\nphi = 0.5\nseed = 4\n[flow]\nrate = 5.0\n[contact]\nk0 = 1e5\n"
                       << "[run]\nstrain = 0.1\nstrain_min = 0.05\n[output]\nsample_every = 0.002\n"
                       << "trajectory_every = 0.01\n[analysis]\nsample_every = 0.02\n";
  fs::remove(out);
  const auto r = sh(fmt::format("run {} --set integrator.dt={} --quiet -o {}", scene.string(), dt, out.string()));
  EXPECT_EQ(r.code, 0) << r.out;
  return out.string();
}

// estimate_mean of the samples with lo < strain <= hi, picked here by hand.
analysis::MeanEstimate by_hand(const std::string& file, const std::string& series, double lo, double hi) {
  const auto f = io::h5::File::open(file);
  const auto strain = f.read<double>("timeseries/strain"), v = f.read<double>("timeseries/" + series);
  std::vector<double> in;
  for (std::size_t i = 0; i < strain.size(); ++i)
    if (strain[i] > lo && strain[i] <= hi) in.push_back(v[i]);
  return analysis::estimate_mean(in);
}

TEST(SummaryWindow, TheRunsWindowGivesItsSummaryAndAnotherTheSamplesInIt) {
  const std::string a = run("window.h5", 1e-4);
  const auto sum = io::h5::File::open(a).open_group("summary");
  // At run.strain_min, to the end: /summary's own numbers, recomputed from /timeseries.
  const auto own = sh("summary --json " + a + " --strain-min 0.05");
  ASSERT_EQ(own.code, 0) << own.out;
  EXPECT_EQ(json_field(own.out, "eta_r"), sum.attr_double("eta_r_mean")) << own.out;
  EXPECT_EQ(json_field(own.out, "eta_r_error"), sum.attr_double("eta_r_error")) << own.out;
  EXPECT_EQ(json_field(own.out, "mean_contacts"), sum.attr_double("mean_contacts_mean")) << own.out;
  EXPECT_EQ(json_field(own.out, "mean_contacts_error"), sum.attr_double("mean_contacts_error")) << own.out;

  // (0.02, 0.06]: the samples in it.
  const auto mid = sh("summary --json " + a + " --strain-min 0.02 --strain-max 0.06");
  ASSERT_EQ(mid.code, 0) << mid.out;
  const auto eta = by_hand(a, "eta_r", 0.02, 0.06), contacts = by_hand(a, "mean_contacts", 0.02, 0.06);
  EXPECT_NEAR(double(eta.n), 20.0, 1.0);  // samples every 0.002, the ends up to rounding
  EXPECT_EQ(json_field(mid.out, "eta_r"), eta.mean) << mid.out;
  EXPECT_EQ(json_field(mid.out, "eta_r_error"), eta.error) << mid.out;
  EXPECT_EQ(json_field(mid.out, "mean_contacts"), contacts.mean) << mid.out;
  EXPECT_EQ(json_field(mid.out, "strain_max"), 0.06) << mid.out;
  EXPECT_NE(json_field(mid.out, "eta_r"), json_field(own.out, "eta_r")) << "another window, another mean";
  // R_k average /analysis over the run's own window: not shown for another.
  EXPECT_EQ(mid.out.find("R_4"), std::string::npos) << mid.out;
  EXPECT_NE(sh("summary --json " + a).out.find("\"R_4\":"), std::string::npos);

  // --strain-max alone keeps the run's strain_min as the lower end.
  const auto upto = sh("summary --json " + a + " --strain-max 0.08");
  ASSERT_EQ(upto.code, 0) << upto.out;
  EXPECT_EQ(json_field(upto.out, "eta_r"), by_hand(a, "eta_r", 0.05, 0.08).mean) << upto.out;
  EXPECT_EQ(json_field(upto.out, "strain_min"), 0.05) << upto.out;
}

TEST(SummaryReference, PositionRmsIsThatOfTheTwoRunsFrames) {
  const std::string a = run("dt.h5", 1e-4), b = run("half-dt.h5", 5e-5);
  const auto same = sh("summary --json " + a + " --reference " + a + " --frame 0");
  ASSERT_EQ(same.code, 0) << same.out;
  EXPECT_EQ(json_field(same.out, "position_rms"), 0.0) << same.out;
  for (const int frame : {0, -1}) {
    const auto r = sh(fmt::format("summary --json {} --reference {} --frame {}", b, a, frame));
    ASSERT_EQ(r.code, 0) << r.out;
    const double expected =
        analysis::position_rms(io::read_trajectory_frame(a, frame).snap, io::read_trajectory_frame(b, frame).snap);
    EXPECT_EQ(json_field(r.out, "position_rms"), expected) << r.out;
    // dt and dt/2 from one start: apart, but by far less than a diameter
    EXPECT_GT(expected, 0.0);
    EXPECT_LT(expected, 0.05);
  }
  const auto text = sh(fmt::format("summary {} --reference {} --frame 0", b, a));
  EXPECT_NE(text.out.find("position RMS"), std::string::npos) << text.out;
}

}  // namespace
}  // namespace thicken
