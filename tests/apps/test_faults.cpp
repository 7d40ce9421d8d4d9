// Faults that must lose nothing (issue 23 item 4): a disk that fills during a run, an output on a
// read-only file system, and SIGKILL while checkpoints are being written.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/mount.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <tuple>

#include "io/checkpoint.hpp"
#include "io/h5.hpp"
#include "run_thicken.hpp"

namespace fs = std::filesystem;
using thicken::testing::sh;

namespace {

fs::path tmp(const std::string& name) { return thicken::testing::scratch_path("thicken-test-faults", name); }

// 400 particles at phi 0.5: about 10^4 steps per second, a sample every 0.005 strain.
std::string scene(const std::string& name, const std::string& extra) {
  const fs::path p = tmp(name);
  std::ofstream(p) << "[system]\nN = 400\nphi = 0.5\nseed = 3\n[flow]\nrate = 5.0\n[contact]\nk0 = 1e5\n"
                   << "[run]\nstrain = 1.0\nstrain_min = 0.05\n[output]\nsample_every = 0.005\n"
                   << extra;
  return p.string();
}

// A small tmpfs at `dir`, or the reason it cannot be had (not root, no mount in this container).
std::string mount_tmpfs(const fs::path& dir, const std::string& size, bool read_only = false) {
  fs::create_directories(dir);
  ::umount2(dir.c_str(), MNT_DETACH);  // a mount left by an interrupted run of this test
  if (::mount("tmpfs", dir.c_str(), "tmpfs", read_only ? MS_RDONLY : 0, ("size=" + size).c_str()) != 0)
    return std::string("cannot mount a tmpfs at ") + dir.string() + ": " + std::strerror(errno);
  return "";
}

struct Unmount {
  fs::path dir;
  ~Unmount() { ::umount2(dir.c_str(), MNT_DETACH); }
};

}  // namespace

// The output's disk fills during a run: the run stops with exit 1 (not bad input: the scene and the
// output were fine when it started, conventions.md "1 anything else"), names the file, and the
// output still holds the samples flushed before, intact.
TEST(FullDisk, TheRunSaysSoAndTheSamplesBeforeStayReadable) {
  const fs::path disk = tmp("disk");
  // 3 MB: two checkpoints (~0.5 MB each, one a temporary) and the output, whose trajectory (9.6 KB a
  // frame, every 0.001 strain) fills the rest long before run.strain = 1.
  if (const std::string why = mount_tmpfs(disk, "3m"); !why.empty()) GTEST_SKIP() << why;
  const Unmount unmount{disk};
  const fs::path out = disk / "run.h5";
  // Checkpoints flush the output every 0.02 strain: the samples up to the last one are on disk.
  const auto r = sh("run " + scene("full.toml", "checkpoint_every = 0.02\ntrajectory_every = 0.001\n") +
                    " --threads 1 --quiet -o " + out.string());
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_NE(r.out.find(disk.string()), std::string::npos) << r.out;  // the file that could not be written
  EXPECT_NE(r.out.find("No space left on device"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("the output " + out.string() + " holds"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("HDF5-DIAG"), std::string::npos) << r.out;

  // What was flushed is a readable file, and intact: its samples are bit for bit those of the same
  // run on a disk with room.
  auto f = thicken::io::h5::File::open(out.string());
  const auto strain = f.read<double>("timeseries/strain");
  const auto stress = f.read<double>("timeseries/stress");
  ASSERT_GE(strain.size(), 4u) << "at least the samples before the first checkpoint (0.02 strain)";
  ASSERT_EQ(stress.size(), 6 * strain.size());
  const fs::path ref = tmp("full-ref.h5");
  ASSERT_EQ(sh("run " + scene("full.toml", "checkpoint_every = 0.02\ntrajectory_every = 0.001\n") +
               " --threads 1 --quiet --set run.strain=" + std::to_string(strain.back() + 0.001) + " -o " + ref.string())
                .code,
            0);
  auto g = thicken::io::h5::File::open(ref.string());
  const auto ref_strain = g.read<double>("timeseries/strain");
  const auto ref_stress = g.read<double>("timeseries/stress");
  ASSERT_EQ(ref_strain.size(), strain.size());
  for (std::size_t i = 0; i < strain.size(); ++i) ASSERT_EQ(strain[i], ref_strain[i]) << i;
  for (std::size_t i = 0; i < stress.size(); ++i) ASSERT_EQ(stress[i], ref_stress[i]) << i;
  // The checkpoint on disk, if any, is whole (written to a temporary name, then renamed).
  if (fs::exists(out.string() + ".ckpt")) {
    std::string toml;
    EXPECT_NO_THROW(thicken::io::read_checkpoint(out.string() + ".ckpt", &toml));
  }
  EXPECT_FALSE(fs::exists(out.string() + ".lock"));
}

// An output folder that cannot be written (a read-only mount: permissions do not stop root) is
// refused when the run starts, with exit 2, before anything runs.
TEST(FullDisk, AReadOnlyOutputIsRefusedAtStart) {
  const fs::path disk = tmp("rodisk");
  if (const std::string why = mount_tmpfs(disk, "1m", true); !why.empty()) GTEST_SKIP() << why;
  const Unmount unmount{disk};
  const auto r = sh("run " + scene("ro.toml", "") + " --quiet -o " + (disk / "run.h5").string());
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("-o " + (disk / "run.h5").string()), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("is not writable (Read-only file system)"), std::string::npos) << r.out;
}

// A sweep whose points' folder cannot be written is refused at start with exit 2 (before, each point
// failed and the sweep exited 1), and nothing runs.
TEST(FullDisk, AReadOnlySweepFolderIsRefusedAtStart) {
  const fs::path disk = tmp("rosweep");
  if (const std::string why = mount_tmpfs(disk, "1m", true); !why.empty()) GTEST_SKIP() << why;
  const Unmount unmount{disk};
  const fs::path sweep = tmp("rosweep.toml");
  std::ofstream(sweep) << "scene = \"" << scene("rosweep-scene.toml", "") << "\"\noutput = \"" << disk.string()
                       << "\"\n[grid]\n\"flow.rate\" = [5]\n";
  const auto r = sh("sweep " + sweep.string() + " --quiet");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find(sweep.string() + ": output"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("is not writable (Read-only file system)"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::is_empty(disk));
}

// SIGKILL at random moments while checkpoints are written back to back: the checkpoint on disk is
// always a whole one that --restart loads, and a temporary left by a kill does not disturb the
// next run.
TEST(CheckpointCrash, TheLastGoodCheckpointSurvivesAKillDuringAWrite) {
  // A checkpoint at every step (checkpoint_every rounds up to one step): most of the run is spent
  // writing them, so most kills land inside a write.
  const std::string sc = scene("ckpt.toml", "checkpoint_every = 1e-9\n");
  const fs::path out = tmp("ckpt.h5"), ckpt = tmp("ckpt.h5.ckpt"), temp = tmp("ckpt.h5.ckpt.tmp");
  for (const auto& p : {out, ckpt, temp}) fs::remove(p);
  std::mt19937 rng(2024);  // fixed: the same kill moments every time
  std::uniform_real_distribution<double> moment(0.3, 1.2);
  int loaded = 0, temps_left = 0;
  double last_step = -1, last_strain = 0;
  for (int round = 0; round < 10; ++round) {
    const std::string args = "run " + sc + (fs::exists(ckpt) ? " --restart " + ckpt.string() : std::string()) +
                             " --quiet -o " + out.string();
    const int code = thicken::testing::run_killed_after(moment(rng), args);
    ASSERT_TRUE(code == 137 || code == 0) << "round " << round << ": exit " << code;
    if (!fs::exists(ckpt)) continue;  // killed before the first checkpoint
    temps_left += fs::exists(temp);
    std::string toml;
    thicken::io::RunProgress progress;
    const auto st = thicken::io::read_checkpoint(ckpt.string(), &toml, &progress);  // throws if torn
    ++loaded;
    EXPECT_FALSE(st.particles.tag.empty());
    EXPECT_TRUE(progress.present);
    EXPECT_GE(double(st.step), last_step) << "a checkpoint never goes back";
    last_step = double(st.step);
    last_strain = st.strain0 + 5.0 * st.time;  // flow.rate = 5
  }
  ASSERT_GT(loaded, 0) << "no round lived long enough to write a checkpoint";
  RecordProperty("checkpoints_loaded", loaded);
  RecordProperty("temporaries_left_by_kills", temps_left);
  std::printf("%d checkpoints loaded after kills, %d kills left a temporary (a write in progress)\n", loaded,
              temps_left);
  // The next run continues from the checkpoint to the end, even past a torn temporary (planted
  // here, so that the case is tested whatever the kills hit).
  std::ofstream(temp, std::ios::binary) << "torn: half a checkpoint\n";
  const auto r = sh("run " + sc + " --set run.strain=" + std::to_string(last_strain + 0.01) + " --restart " +
                    ckpt.string() + " --quiet -o " + out.string());
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_FALSE(fs::exists(temp)) << "the last checkpoint write replaced the temporary";
  std::string toml;
  EXPECT_GT(thicken::io::read_checkpoint(ckpt.string(), &toml).step, static_cast<std::uint64_t>(last_step));
}

// Another command writing a file a run is writing (issue 32): analyze, pack and export take the same
// output lock as run, so each is refused with exit 2 naming the run, and the run's checkpoint is
// locked too, and its temporary (a file there was renamed over the checkpoint: the other command
// failed at its end). Before, both succeeded and the run's /timeseries was unreadable while it exited 0.
TEST(Concurrency, EveryCommandThatWritesRefusesAFileARunIsWriting) {
  const fs::path live = tmp("live.dump"), lock = tmp("live.dump.lock"), input = tmp("frames.h5");
  for (const auto& p : {live, lock, input}) fs::remove(p);
  ASSERT_EQ(sh("run " + scene("frames.toml", "trajectory_every = 0.005\n") + " --set run.strain=0.01 --quiet -o " +
               input.string())
                .code,
            0);
  // A run long enough to be still writing when it is killed below (its output named like a dump, so
  // that export ovito's PREFIX.dump can collide with it).
  const std::string cmd = std::string(THICKEN_BINARY_DIR) + "/thicken run " + scene("live.toml", "") +
                          " --set run.strain=50 --quiet -o " + live.string() + " > /dev/null 2>&1 & echo $!";
  FILE* p = popen(cmd.c_str(), "r");
  long pid = 0;
  ASSERT_EQ(std::fscanf(p, "%ld", &pid), 1);
  pclose(p);
  for (int i = 0; i < 200 && !fs::exists(lock); ++i) usleep(50000);
  ASSERT_TRUE(fs::exists(lock));
  const std::string held = "another run (process " + std::to_string(pid) + ") is writing this output";
  const std::string prefix = (live.parent_path() / live.stem()).string();  // PREFIX.dump is the run's output
  for (const std::string& args :
       {"analyze " + input.string() + " -o " + live.string(), "pack --N 100 -o " + live.string(),
        "pack --N 100 -o " + live.string() + ".ckpt", "pack --N 100 -o " + live.string() + ".ckpt.tmp",
        "export ovito " + input.string() + " -o " + prefix}) {
    const auto r = sh(args);
    EXPECT_EQ(r.code, 2) << args << "\n" << r.out;
    EXPECT_NE(r.out.find(held), std::string::npos) << args << "\n" << r.out;
  }
  EXPECT_FALSE(fs::exists(prefix + ".bonds.dump")) << "export ovito wrote nothing";
  ::kill(static_cast<pid_t>(pid), SIGKILL);
}

// An output another program replaces while the run writes it (here: renamed over, while the run is
// stopped) is an error at the end (exit 1 naming the file), not a success.
TEST(Concurrency, AnOutputReplacedWhileTheRunWritesItIsAnError) {
  const fs::path out = tmp("replaced.h5"), other = tmp("replaced-by.h5"), log = tmp("replaced.log"),
                 code = tmp("replaced.code");
  for (const auto& f : {out, code}) fs::remove(f);
  // The run in the background; its exit code lands in `code` when it ends.
  const std::string cmd = "(" + std::string(THICKEN_BINARY_DIR) + "/thicken run " + scene("replaced.toml", "") +
                          " --set run.strain=1 --quiet -o " + out.string() + " > " + log.string() +
                          " 2>&1 & echo $!; wait $!; echo $? > " + code.string() + ") &";
  FILE* p = popen(cmd.c_str(), "r");
  long pid = 0;
  ASSERT_EQ(std::fscanf(p, "%ld", &pid), 1);
  pclose(p);
  for (int i = 0; i < 6000 && !fs::exists(out); ++i) usleep(10000);
  ASSERT_EQ(::kill(static_cast<pid_t>(pid), SIGSTOP), 0);
  std::ofstream(other) << "another program's file\n";
  fs::rename(other, out);
  ::kill(static_cast<pid_t>(pid), SIGCONT);
  const auto ended = [&] { return fs::exists(code) && fs::file_size(code) > 0; };
  for (int i = 0; i < 60000 && !ended(); ++i) usleep(10000);
  int exit_code = -1;
  std::ifstream(code) >> exit_code;
  EXPECT_EQ(exit_code, 1);
  std::ifstream in(log);
  const std::string said((std::istreambuf_iterator<char>(in)), {});
  EXPECT_NE(said.find(out.string() + ": the output was removed or replaced by another program"), std::string::npos)
      << said;
}

// A sweep running its points is the one writer of its folder (issue 32, verified again): while it
// runs, `--summary`, a second sweep, `--point` of a running point and `thicken run` on a point's
// output are each refused with exit 2 naming the holder, and the table is left as it was.
TEST(Concurrency, ASweepIsTheOneWriterOfItsTableAndItsPoints) {
  const fs::path dir = tmp("live-sweep");
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path sweep = dir / "sweep.toml", pts = dir / "pts";
  const std::string base = scene("live-sweep.toml", "");
  std::ofstream(sweep) << "scene = \"" << base << "\"\noutput = \"pts\"\njobs = 1\n"
                       << "[set]\n\"run.strain\" = 50\n[grid]\n\"flow.rate\" = [5, 6]\n";
  const std::string cmd =
      std::string(THICKEN_BINARY_DIR) + "/thicken sweep " + sweep.string() + " --quiet > /dev/null 2>&1 & echo $!";
  FILE* p = popen(cmd.c_str(), "r");
  long pid = 0;
  ASSERT_EQ(std::fscanf(p, "%ld", &pid), 1);
  pclose(p);
  const fs::path running = pts / "rate-5.running", lock = pts / "rate-5.h5.lock";
  for (int i = 0; i < 400 && !(fs::exists(running) && fs::exists(lock)); ++i) usleep(50000);
  ASSERT_TRUE(fs::exists(running) && fs::exists(lock));
  const auto bytes = [](const fs::path& f) {
    std::ifstream in(f, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), {});
  };
  const std::string table = fs::exists(pts / "summary.csv") ? bytes(pts / "summary.csv") : "";
  const std::string sweeping = "another thicken sweep (process " + std::to_string(pid) + ")";
  for (const auto& [args, said] :
       {std::pair{"sweep " + sweep.string() + " --summary", sweeping},
        std::pair{"sweep " + sweep.string(), std::string("one sweep per folder at a time")},
        std::pair{"sweep " + sweep.string() + " --point 0", std::string("point rate-5 is being run by process")},
        std::pair{"run " + base + " --quiet -o " + (pts / "rate-5.h5").string(),
                  std::string("is writing this output")}}) {
    const auto r = sh(args);
    EXPECT_EQ(r.code, 2) << args << "\n" << r.out;
    EXPECT_NE(r.out.find(said), std::string::npos) << args << "\n" << r.out;
  }
  EXPECT_EQ(fs::exists(pts / "summary.csv") ? bytes(pts / "summary.csv") : "", table) << "the table was rewritten";
  ::kill(static_cast<pid_t>(pid), SIGKILL);
}

// Nothing silently wrong (issue 32): without a solvent (drag.eta0 = 0) eta_r = sigma_xz / (eta0
// rate) has no value, as at rate 0; its /summary held eta_r_mean = nan, and `thicken summary` (and a
// sweep's table) showed a rate-0 run's eta_r, and a k's R_k without an analysed snapshot, as 0 +- 0.
TEST(NothingSilentlyWrong, AnEtaRWithoutAValueIsNoneNotANanOrAZero) {
  for (const auto& [name, sets, why] :
       {std::tuple{std::string("no-solvent"), std::string("--set drag.eta0=0"), std::string("without a solvent")},
        std::tuple{std::string("no-shear"), std::string("--set flow.rate=0 --set contact.k=1e4"),
                   std::string("undefined at rate 0")}}) {
    const fs::path out = tmp(name + ".h5");
    fs::remove(out);
    const auto r =
        sh("run " + scene(name + ".toml", "") + " " + sets +
           " --set run.strain=0.004 --set run.strain_min=0.002 --set output.sample_every=0.001 -o " + out.string());
    ASSERT_EQ(r.code, 0) << r.out;
    EXPECT_NE(r.out.find("  eta_r             undefined"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("nan"), std::string::npos) << r.out;
    const auto f = thicken::io::h5::File::open(out.string());
    const auto sum = f.open_group("summary");
    EXPECT_EQ(sum.attr_int64("eta_r_samples"), 0);
    EXPECT_NE(sum.attr_string("eta_r_method").find(why), std::string::npos);
    for (const auto& a : sum.attr_names()) {
      double v = 0;
      try {
        v = sum.attr_double(a);
      } catch (const std::exception&) {
        continue;  // a string (the methods, the status)
      }
      EXPECT_FALSE(std::isnan(v)) << name << ": /summary " << a;
    }
    const auto s = sh("summary " + out.string());
    EXPECT_EQ(s.code, 0) << s.out;
    EXPECT_NE(s.out.find("eta_r -"), std::string::npos) << s.out;
    EXPECT_NE(s.out.find("R_4 -"), std::string::npos) << s.out;  // no analysed snapshot past strain_min
  }
}
