// thicken sweep with [refine] (io/sweep_refine.hpp): a sweep of two rates adds the middles where
// eta_r changes, round after round, runs them, tabulates them; a second call finds them done and
// adds nothing; the dry run bounds what refinement may add; a `by` that is no column is refused.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "tests/apps/run_thicken.hpp"

namespace thicken {
namespace {

namespace fs = std::filesystem;
using testing::sh;

fs::path tmp(const std::string& name) { return testing::scratch_path("thicken-test-sweep-refine", name); }

std::string refine_sweep(const std::string& name, const fs::path& folder, const std::string& by) {
  const fs::path p = tmp(name);
  std::ofstream(p) << "scene = \"" << THICKEN_SOURCE_DIR << "/scenes/quick.toml\"\noutput = \"" << folder.string()
                   << "\"\njobs = 2\nthreads = 1\n[set]\nsystem.N = 300\nrun.strain = 0.2\nrun.strain_min = 0.05\n"
                   << "analysis.sample_every = 0.02\n[grid]\nflow.rate = [1, 16]\n"
                   << "[refine]\nkey = \"flow.rate\"\nby = \"" << by << "\"\nthreshold = 1e-9\nrounds = 2\n";
  return p.string();
}

TEST(SweepRefine, TheMiddlesAreRunRoundByRoundAndAResumeAddsNothing) {
  const fs::path d = tmp("refined");
  fs::remove_all(d);
  const std::string s = refine_sweep("refined.toml", d, "eta_r");
  const auto dry = sh("sweep " + s + " --dry-run");
  ASSERT_EQ(dry.code, 0) << dry.out;
  EXPECT_NE(dry.out.find("at most 3 points"), std::string::npos) << dry.out;  // (2 - 1)(2^2 - 1)
  const auto r = sh("sweep " + s + " --quiet");
  ASSERT_EQ(r.code, 0) << r.out;
  // eta_r differs between any two rates: round 1 adds 4 = sqrt(1 * 16), round 2 adds 2 and 8.
  for (const char* p : {"rate-1", "rate-2", "rate-4", "rate-8", "rate-16"})
    EXPECT_TRUE(fs::exists(d / (std::string(p) + ".done"))) << p << "\n" << r.out;
  EXPECT_FALSE(fs::exists(d / "rate-1.41.done")) << "a third round ran";
  std::ifstream csv(d / "summary.csv");
  int rows = -1;
  for (std::string line; std::getline(csv, line);) ++rows;
  EXPECT_EQ(rows, 5);
  const auto again = sh("sweep " + s);
  ASSERT_EQ(again.code, 0) << again.out;
  EXPECT_NE(again.out.find("5 points: 5 done"), std::string::npos) << again.out;
  EXPECT_EQ(again.out.find("[refine] adds"), std::string::npos) << again.out;
}

TEST(SweepRefine, AByThatIsNoColumnIsRefusedNamingIt) {
  const fs::path d = tmp("no-column");
  fs::remove_all(d);
  const auto r = sh("sweep " + refine_sweep("no-column.toml", d, "R_44") + " --quiet");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("refine.by: 'R_44' is not a column"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace thicken
