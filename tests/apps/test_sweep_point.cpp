// The pieces of a sweep a Slurm job array runs (docs/sweeps.md "On a cluster (Slurm)"), without
// Slurm: `--point i` for each point, one at a time and in any order, then `--summary`, gives the
// same point files and table as one whole sweep; a sweep stopped by SIGTERM (Slurm's scancel and
// time limit) exits 143 with no .running marker left and resumes bit for bit; `--slurm --dry-run`
// writes an array of exactly the points not done.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "tests/apps/h5_compare.hpp"
#include "tests/apps/run_thicken.hpp"
#include "tests/apps/sweep_table.hpp"

namespace thicken {
namespace {

namespace fs = std::filesystem;
using testing::sh;

fs::path tmp(const std::string& name) { return testing::scratch_path("thicken-test-sweep-point", name); }

std::string sweep_file(const std::string& name, const fs::path& folder) {
  const fs::path p = tmp(name);
  std::ofstream(p) << "scene = \"" << THICKEN_SOURCE_DIR << "/scenes/quick.toml\"\noutput = \"" << folder.string()
                   << "\"\njobs = 2\nthreads = 1\ncheckpoint_every = 0.03\n[set]\nsystem.N = 300\nrun.strain = 0.4\n"
                   << "run.strain_min = 0.1\nanalysis.sample_every = 0.02\n[grid]\nflow.rate = [1, 5]\n";
  return p.string();
}

std::string text(const fs::path& p) {
  std::ifstream in(p);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

using testing::table_without_timings;

const char* kPoints[] = {"rate-1", "rate-5"};

TEST(SweepPoint, PointByPointThenSummaryEqualsAWholeSweep) {
  const fs::path whole = tmp("whole"), parts = tmp("parts");
  fs::remove_all(whole), fs::remove_all(parts);
  const std::string sw = sweep_file("whole.toml", whole), sp = sweep_file("parts.toml", parts);
  const auto r = sh("sweep " + sw + " --quiet");
  ASSERT_EQ(r.code, 0) << r.out;

  // The array's script names exactly the points left; nothing is submitted with --dry-run.
  auto dry = sh("sweep " + sp + " --slurm --dry-run --time 10:00");
  ASSERT_EQ(dry.code, 0) << dry.out;
  EXPECT_NE(text(parts / "slurm/array.sh").find("\n#SBATCH --array=0-1\n"), std::string::npos) << dry.out;
  EXPECT_NE(text(parts / "slurm/array.sh").find("\n#SBATCH --time=10:00\n"), std::string::npos) << dry.out;

  // Last point first, by name; then the first, by index: a task each.
  const auto second = sh("sweep " + sp + " --point rate-5");
  ASSERT_EQ(second.code, 0) << second.out;
  EXPECT_TRUE(fs::exists(parts / "rate-5.done"));
  EXPECT_FALSE(fs::exists(parts / "rate-1.h5"));
  EXPECT_FALSE(fs::exists(parts / "summary.csv")) << "a task writes no table";
  dry = sh("sweep " + sp + " --slurm --dry-run");
  EXPECT_NE(text(parts / "slurm/array.sh").find("\n#SBATCH --array=0\n"), std::string::npos) << dry.out;

  const auto first = sh("sweep " + sp + " --point 0");
  ASSERT_EQ(first.code, 0) << first.out;
  const auto again = sh("sweep " + sp + " --point 0");  // a duplicate task: done is done
  EXPECT_EQ(again.code, 0) << again.out;
  EXPECT_NE(again.out.find("1 done, 0 failed before, 0 to run"), std::string::npos) << again.out;
  dry = sh("sweep " + sp + " --slurm --dry-run");
  EXPECT_EQ(dry.code, 0);
  EXPECT_NE(dry.out.find("nothing submitted"), std::string::npos) << dry.out;

  const auto summary = sh("sweep " + sp + " --summary");
  ASSERT_EQ(summary.code, 0) << summary.out;
  for (const char* p : kPoints)
    testing::expect_same_results((whole / (std::string(p) + ".h5")).string(),
                                 (parts / (std::string(p) + ".h5")).string(), testing::kTimingAttributes);
  EXPECT_EQ(table_without_timings(whole / "summary.csv"), table_without_timings(parts / "summary.csv"));

  const auto bad = sh("sweep " + sp + " --point 2");
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.out.find("--point 2: no such point"), std::string::npos) << bad.out;
  const auto stray = sh("sweep " + sp + " --partition long");
  EXPECT_EQ(stray.code, 2) << "--partition without --slurm";
}

TEST(SweepPoint, SigtermStopsCleanlyAndTheResumeIsBitForBit) {
  const fs::path whole = tmp("term-whole"), cut = tmp("term-cut");
  fs::remove_all(whole), fs::remove_all(cut);
  const std::string sw = sweep_file("term-whole.toml", whole), sc = sweep_file("term-cut.toml", cut);
  ASSERT_EQ(sh("sweep " + sw + " --quiet").code, 0);
  int terms = 0, code = -1;
  for (const double t : {0.7, 1.5, 2.5, 600.0}) {
    // --preserve-status: the sweep's own exit code, 143 when it stopped on SIGTERM
    const std::string cmd = "timeout --preserve-status -s TERM " + std::to_string(t) + " " + THICKEN_BINARY_DIR +
                            "/thicken sweep " + sc + " --quiet > /dev/null 2>&1";
    const int status = std::system(cmd.c_str());
    code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    if (code == 0) break;
    ASSERT_EQ(code, 143) << "after " << t << " s";
    ++terms;
    for (const char* p : kPoints) EXPECT_FALSE(fs::exists(cut / (std::string(p) + ".running"))) << p;
  }
  ASSERT_EQ(code, 0);
  ASSERT_GE(terms, 1) << "the sweep was too fast to be stopped midway";
  for (const char* p : kPoints)
    testing::expect_same_results((whole / (std::string(p) + ".h5")).string(), (cut / (std::string(p) + ".h5")).string(),
                                 testing::kTimingAttributes);
  EXPECT_EQ(table_without_timings(whole / "summary.csv"), table_without_timings(cut / "summary.csv"));
}

}  // namespace
}  // namespace thicken
