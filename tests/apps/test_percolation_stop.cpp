// thicken run with percolation targets (run.target_R_error, run/percolation_target.hpp): a run
// whose R_4 is 0 throughout stops once the network has had enough independent snapshots for R's
// binomial floor to reach the target, says so in /summary, and a run stopped and resumed before
// that point stops at the same step; asking a k the analysis does not compute is refused by name.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "io/h5.hpp"
#include "tests/apps/run_thicken.hpp"

namespace thicken {
namespace {

namespace fs = std::filesystem;
using testing::sh;

fs::path tmp(const std::string& name) { return testing::scratch_path("thicken-test-percolation-stop", name); }

// N 300 at rate 1: no 4-neighbour cluster percolates.
const std::string kScene = std::string(THICKEN_SOURCE_DIR) +
                           "/scenes/quick.toml --quiet --threads 1 --set system.N=300 --set flow.rate=1 "
                           "--set run.strain_min=0.2 --set run.strain_window=0.3 --set analysis.sample_every=0.01 "
                           "--set run.target_R_error=0.05 ";

TEST(PercolationStop, ARunStopsWhenRIsKnownAndAResumeStopsAtTheSameStep) {
  const fs::path whole = tmp("whole.h5"), part = tmp("part.h5");
  fs::remove(whole), fs::remove(part);
  const auto w = sh("run " + kScene + "--set run.strain=4 -o " + whole.string());
  ASSERT_EQ(w.code, 0) << w.out;
  const auto f = io::h5::File::open(whole.string());
  const auto sum = f.open_group("summary");
  ASSERT_EQ(sum.attr_string("stopped_on"), "target_error");
  const double stopped = sum.attr_double("strain_simulated");
  EXPECT_LT(stopped, 4.0);
  EXPECT_GE(stopped, 0.5);  // never before strain_min + strain_window
  EXPECT_EQ(sum.attr_double("target_R_error"), 0.05);

  // Stopped at 0.5, before the target holds, then resumed into its output with the whole strain.
  ASSERT_EQ(sh("run " + kScene + "--set run.strain=0.5 --set output.checkpoint_every=0.5 -o " + part.string()).code, 0);
  const auto r = sh("run " + kScene + "--set run.strain=4 --restart " + part.string() + ".ckpt -o " + part.string());
  ASSERT_EQ(r.code, 0) << r.out;
  const auto p = io::h5::File::open(part.string());
  EXPECT_EQ(p.open_group("summary").attr_string("stopped_on"), "target_error");
  EXPECT_EQ(p.open_group("summary").attr_double("strain_simulated"), stopped);
  EXPECT_EQ(p.read<double>("timeseries/eta_r"), f.read<double>("timeseries/eta_r"));
}

TEST(PercolationStop, ATargetOfAKTheAnalysisDoesNotComputeIsRefused) {
  const auto r = sh("run " + kScene + "--set run.strain=1 --set run.target_k=7 -o " + tmp("k7.h5").string());
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("run.target_k"), std::string::npos) << r.out;
  const auto bad = sh("run " + kScene + "--set run.strain=1 --set run.target_R_error=0.7 -o " + tmp("r.h5").string());
  EXPECT_EQ(bad.code, 2) << bad.out;
  EXPECT_NE(bad.out.find("run.target_R_error"), std::string::npos) << bad.out;
}

}  // namespace
}  // namespace thicken
