// thicken run with integrator.dt_error (docs/numerics.md "Time step from its error"): the run is the
// fixed-step run at the chosen step bit for bit, 1 and 2 threads give the same bits, and a restart
// goes on at the step its checkpoint recorded without measuring again.
#include <gtest/gtest.h>

#include <fmt/format.h>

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

fs::path tmp(const std::string& name) { return testing::scratch_path("thicken-test-dt-error", name); }

// Soft contacts without lubrication (tests/run/test_dt_from_error.cpp: a rung above dt_auto is
// taken) and a target error, so that the choice does not depend on run.strain.
std::string scene(int n) {
  const fs::path p = tmp(fmt::format("soft-{}.toml", n));
  std::ofstream(p) << "[system]\nN = " << n << "\nphi = 0.56\nseed = 2\n[flow]\nrate = 1.0\n[contact]\nk0 = 1e4\n"
                   << "[lubrication]\nenabled = false\n"
                   << "[integrator]\ndt_error = 0.25\ndt_settle = 0.2\ndt_window = 0.1\n"
                   << "[run]\nstrain = 0.4\nstrain_min = 0.1\ntarget_error = 0.05\n"
                   << "[output]\nsample_every = 0.01\n[analysis]\nsample_every = 0.05\n";
  return p.string();
}

// Every attribute of /dt_choice and its rungs, as text, wall_s too unless asked not to.
std::string record(const std::string& file, bool with_wall = true) {
  const auto f = io::h5::File::open(file);
  std::string out;
  const auto g = f.open_group("dt_choice");
  auto attrs = [&](const io::h5::Group& x, const std::string& where) {
    for (const auto& a : x.attr_names()) {
      if (a == "wall_s" && !with_wall) continue;
      std::string v;
      try {
        v = fmt::format("{}", x.attr_double(a));
      } catch (const InputError&) {
        v = x.attr_string(a);
      }
      out += where + a + " = " + v + "\n";
    }
  };
  attrs(g, "");
  for (const auto& c : g.children()) attrs(g.open_group(c), c + "/");
  return out;
}

double attr(const std::string& file, const std::string& group, const std::string& name) {
  return io::h5::File::open(file).open_group(group).attr_double(name);
}

TEST(DtError, TheRunIsTheFixedStepRunAtTheChosenStep) {
  const std::string s = scene(300);
  const fs::path chosen = tmp("chosen.h5"), fixed = tmp("fixed.h5");
  const auto r = sh("run " + s + " --threads 1 -o " + chosen.string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("dt from error"), std::string::npos) << r.out;
  const double dt = attr(chosen.string(), "dt_choice", "dt");
  EXPECT_GT(dt, attr(chosen.string(), "dt_choice", "dt_auto"));  // a rung above dt_auto was taken
  EXPECT_EQ(attr(chosen.string(), "summary", "dt"), dt);
  // The same scene without the option at that step, to the last digit.
  ASSERT_EQ(sh(fmt::format("run {} --quiet --threads 1 --set integrator.dt_error=0 --set integrator.dt={:.17g} -o {}",
                           s, dt, fixed.string()))
                .code,
            0);
  testing::expect_same_results(chosen.string(), fixed.string(), testing::kTimingAttributes);
}

TEST(DtError, OneAndTwoThreadsGiveTheSameBits) {
  const std::string s = scene(700);  // above the engine's serial threshold (512 particles)
  const fs::path one = tmp("one.h5"), two = tmp("two.h5");
  ASSERT_EQ(sh("run " + s + " --quiet --threads 1 -o " + one.string()).code, 0);
  ASSERT_EQ(sh("run " + s + " --quiet --threads 2 -o " + two.string()).code, 0);
  testing::expect_same_results(one.string(), two.string(), testing::kTimingAttributes);
  EXPECT_EQ(record(one.string(), false), record(two.string(), false));
}

TEST(DtError, ARestartGoesOnAtTheRecordedStep) {
  const std::string s = scene(300);
  const fs::path whole = tmp("whole.h5"), part = tmp("part.h5"), ckpt = tmp("part.h5.ckpt"), moved = tmp("moved.h5");
  fs::remove(ckpt);
  ASSERT_EQ(sh("run " + s + " --quiet --threads 1 -o " + whole.string()).code, 0);
  // Half the run with checkpoints, then the rest from its last one: into its own output, and a copy
  // of that checkpoint into a new output.
  ASSERT_EQ(
      sh("run " + s + " --quiet --threads 1 --set run.strain=0.2 --set output.checkpoint_every=0.1 -o " + part.string())
          .code,
      0);
  const std::string first = record(part.string());
  const fs::path copy = tmp("copy.ckpt");
  fs::copy_file(ckpt, copy, fs::copy_options::overwrite_existing);
  const auto r = sh("run " + s + " --threads 1 --set output.checkpoint_every=0.1 --restart " + ckpt.string() + " -o " +
                    part.string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(r.out.find("measuring"), std::string::npos) << r.out;
  ASSERT_EQ(sh("run " + s + " --quiet --threads 1 --set output.checkpoint_every=0.1 --restart " + copy.string() +
               " -o " + moved.string())
                .code,
            0);
  // The record the first part measured, its wall time too: copied, not measured again.
  EXPECT_EQ(record(part.string()), first);
  EXPECT_EQ(record(moved.string()), first);
  // And the continued run is the run that never stopped.
  testing::expect_same_results(whole.string(), part.string(), testing::kTimingAttributes);
  EXPECT_EQ(record(whole.string(), false), record(part.string(), false));
}

TEST(DtError, ARestartWithAnotherFractionIsRefused) {
  const std::string s = scene(300);
  const fs::path out = tmp("refused.h5"), ckpt = tmp("refused.h5.ckpt");
  fs::remove(ckpt);
  ASSERT_EQ(
      sh("run " + s + " --quiet --threads 1 --set run.strain=0.2 --set output.checkpoint_every=0.1 -o " + out.string())
          .code,
      0);
  const auto r = sh("run " + s + " --quiet --threads 1 --set integrator.dt_error=0.5 --restart " + ckpt.string() +
                    " -o " + out.string());
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("integrator.dt_error"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace thicken
