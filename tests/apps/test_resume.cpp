// A run killed (SIGKILL) at several moments and restarted from its checkpoint each time ends with
// the same output as a run that never stopped: every dataset bit for bit (time series, analysis,
// trajectory, spectrum) and every summary figure but the wall times. Between kills the file must
// stay readable. io/resume.hpp, io/checkpoint.hpp RunProgress.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "io/h5.hpp"
#include "tests/apps/h5_compare.hpp"
#include "tests/apps/run_thicken.hpp"

namespace thicken {
namespace {

namespace fs = std::filesystem;
using testing::sh;

fs::path tmp(const std::string& name) { return testing::scratch_path("thicken-test-resume", name); }

std::string scene() {
  const fs::path p = tmp("resume.toml");
  std::ofstream(p) << "[system]\nN = 400\nphi = 0.5\nseed = 5\n[flow]\nrate = 5.0\n[contact]\nk0 = 1e5\n"
                   << "[thermal]\nlubrication_noise = true\n[run]\nstrain = 1.6\nstrain_min = 0.1\n"
                   << "[output]\nsample_every = 0.005\ntrajectory_every = 0.1\ncheckpoint_every = 0.04\n"
                   << "[analysis]\nsample_every = 0.02\n";
  return p.string();
}

TEST(Resume, KilledRepeatedlyAndRestartedEqualsAnUninterruptedRun) {
  const std::string s = scene();
  const fs::path whole = tmp("whole.h5"), part = tmp("part.h5"), ckpt = tmp("part.h5.ckpt");
  fs::remove(part), fs::remove(ckpt);
  ASSERT_EQ(sh("run " + s + " --quiet --threads 1 -o " + whole.string()).code, 0);
  // Kill after these many seconds: early kills may land before the first checkpoint (the attempt
  // then starts again from the scene), later ones between checkpoints.
  int killed = 0, resumed_after_kill = 0, code = -1;
  for (const double t : {0.4, 0.5, 0.6, 0.7, 0.9, 1.2, 2.0, 4.0, 8.0, 600.0}) {
    const bool restart = fs::exists(ckpt);
    std::string said;
    code = testing::run_killed_after(
        t, "run " + s + " --quiet --threads 1 -o " + part.string() + (restart ? " --restart " + ckpt.string() : ""),
        &said);
    resumed_after_kill += restart && killed > 0;
    if (code == 0) break;
    ASSERT_EQ(code, 137) << "attempt after " << t << " s" << (restart ? " (a restart)" : "") << ":\n" << said;
    ++killed;
    if (fs::exists(part)) {  // what it wrote so far stays readable
      const auto f = io::h5::File::open(part.string());
      EXPECT_NO_THROW((void)f.read<double>("timeseries/strain"));
    }
  }
  ASSERT_EQ(code, 0);
  std::printf("killed %d times, resumed from a checkpoint %d times\n", killed, resumed_after_kill);
  ASSERT_GE(killed, 2) << "the run was too fast to be killed midway";
  ASSERT_GE(resumed_after_kill, 2);
  testing::expect_same_results(whole.string(), part.string(), testing::kTimingAttributes);
}

// A checkpoint of a run whose output is gone starts a new output at the checkpoint, with a warning;
// its first sample is exact too (the sample in progress is in the checkpoint).
TEST(Resume, RestartIntoANewFileContinuesTheSampleInProgress) {
  const std::string s = scene();
  const fs::path whole = tmp("whole2.h5"), part = tmp("part2.h5"), rest = tmp("rest2.h5");
  ASSERT_EQ(sh("run " + s + " --quiet --threads 1 --set run.strain=0.3 -o " + whole.string()).code, 0);
  // 0.1013 is no multiple of sample_every: the checkpoint at the end falls inside a sample
  ASSERT_EQ(sh("run " + s + " --quiet --threads 1 --set run.strain=0.1013 --set output.checkpoint_every=0.1013 -o " +
               part.string())
                .code,
            0);
  fs::remove(rest);
  const auto r = sh("run " + s + " --quiet --threads 1 --set run.strain=0.3 --restart " + part.string() + ".ckpt -o " +
                    rest.string());
  ASSERT_EQ(r.code, 0) << r.out;
  // Said, since its averages leave out the samples before the checkpoint.
  EXPECT_NE(r.out.find("warning: " + rest.string() + " does not hold the run of " + part.string() + ".ckpt"),
            std::string::npos)
      << r.out;
  const auto a = io::h5::File::open(whole.string()), b = io::h5::File::open(rest.string());
  const auto sa = a.read<double>("timeseries/stress"), sb = b.read<double>("timeseries/stress");
  ASSERT_GT(sb.size(), 6u);
  for (std::size_t i = 0; i < sb.size(); ++i) ASSERT_EQ(sa[sa.size() - sb.size() + i], sb[i]) << i;
}

// A truncated or foreign checkpoint is refused with exit 2 and the reason, and nothing is written.
TEST(Resume, ACorruptCheckpointIsRefused) {
  const std::string s = scene();
  const fs::path part = tmp("corrupt.h5"), cut = tmp("cut.ckpt"), junk = tmp("junk.ckpt"), out = tmp("never.h5");
  ASSERT_EQ(sh("run " + s + " --quiet --threads 1 --set run.strain=0.05 -o " + part.string()).code, 0);
  fs::copy_file(part.string() + ".ckpt", cut, fs::copy_options::overwrite_existing);
  fs::resize_file(cut, fs::file_size(cut) / 2);
  std::ofstream(junk) << "not a checkpoint at all\n";
  fs::remove(out);
  for (const auto& [file, reason] : {std::pair{cut, "truncated file"}, std::pair{junk, "not a readable HDF5 file"}}) {
    const auto r = sh("run " + s + " --quiet --restart " + file.string() + " -o " + out.string());
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_NE(r.out.find(file.string()), std::string::npos) << r.out;
    EXPECT_NE(r.out.find(reason), std::string::npos) << r.out;
    EXPECT_FALSE(fs::exists(out));
  }
}

}  // namespace
}  // namespace thicken
