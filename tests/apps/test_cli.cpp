// The thicken executable end to end: exit codes and messages for bad input, the output file of a
// run, and `thicken analyze` reproducing the in-situ analysis from the trajectory and from a dump.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "io/h5.hpp"
#include "io/lammps_data.hpp"
#include "io/lammps_dump.hpp"
#include "io/trajectory.hpp"

#include "run_thicken.hpp"

namespace fs = std::filesystem;
using namespace thicken;

namespace {

using thicken::testing::Result;
using thicken::testing::sh;

fs::path tmp(const std::string& name) { return thicken::testing::scratch_path("thicken-test-cli", name); }

// A small, fast scene: 400 particles at phi 0.5, a short strain, every term on.
std::string small_scene(const std::string& extra = "") {
  const fs::path p = tmp("small.toml");
  std::ofstream(p) << "[system]\nN = 400\nphi = 0.5\nseed = 3\n[flow]\nrate = 5.0\n[contact]\nk0 = 1e5\n"
                   << "[thermal]\nlubrication_noise = true\n[run]\nstrain = 0.2\nstrain_min = 0.05\n"
                   << "[output]\nsample_every = 0.005\ntrajectory_every = 0.05\n[analysis]\nsample_every = 0.05\n"
                   << extra;
  return p.string();
}

}  // namespace

TEST(Cli, BadInputExitsWithCode2BeforeWritingOutput) {
  const fs::path out = tmp("never.h5");
  fs::remove(out);
  const auto missing = sh("run /no/such/scene.toml -o " + out.string());
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.out.find("/no/such/scene.toml"), std::string::npos) << missing.out;
  const auto unknown = sh("run " + small_scene() + " --set contact.mu_s=1 -o " + out.string());
  EXPECT_EQ(unknown.code, 2);
  EXPECT_NE(unknown.out.find("contact.mu_s"), std::string::npos) << unknown.out;
  EXPECT_NE(unknown.out.find("did you mean 'contact.mu'"), std::string::npos) << unknown.out;
  const auto range = sh("run " + small_scene() + " --set integrator.dt=-1 -o " + out.string());
  EXPECT_EQ(range.code, 2);
  EXPECT_NE(range.out.find("integrator.dt"), std::string::npos) << range.out;
  EXPECT_FALSE(fs::exists(out));
  const auto dump = tmp("truncated.dump");
  std::ofstream(dump) << "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n5\nITEM: BOX BOUNDS pp pp pp\n0 5\n";
  const auto bad = sh("analyze " + dump.string() + " -o " + out.string());
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.out.find("truncated.dump"), std::string::npos) << bad.out;
  EXPECT_FALSE(fs::exists(out));
}

TEST(Cli, RunWritesTimeSeriesSummaryAndAnalysisThatAnalyzeReproduces) {
  const fs::path out = tmp("run.h5");
  const auto r = sh("run " + small_scene() + " --quiet -o " + out.string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("eta_r"), std::string::npos);
  EXPECT_NE(r.out.find("+-"), std::string::npos);
  EXPECT_NE(r.out.find("particle-steps/s"), std::string::npos);

  auto f = io::h5::File::open(out.string());
  const auto strain = f.read<double>("timeseries/strain");
  const auto stress = f.read<double>("timeseries/stress");
  // Samples every 0.005 strain up to 0.2 (the step count rounds, so the last may fall just short).
  ASSERT_GE(strain.size(), 39u);
  ASSERT_LE(strain.size(), 40u);
  EXPECT_NEAR(strain.back(), 0.2, 0.0051);
  ASSERT_EQ(stress.size(), 6 * strain.size());
  // The term datasets add up to the total stress.
  std::vector<double> sum(stress.size(), 0.0);
  for (const char* t : {"contact", "friction", "lubrication", "brownian", "kinetic"}) {
    const auto part = f.read<double>(std::string("timeseries/stress_") + t);
    ASSERT_EQ(part.size(), stress.size()) << t;
    for (std::size_t i = 0; i < sum.size(); ++i) sum[i] += part[i];
  }
  for (std::size_t i = 0; i < sum.size(); ++i) ASSERT_NEAR(sum[i], stress[i], 1e-9 * (1 + std::abs(stress[i])));
  const auto summary = f.open_group("summary");
  EXPECT_GT(summary.attr_double("eta_r_mean"), 0.0);
  EXPECT_GT(summary.attr_double("eta_r_error"), 0.0);
  EXPECT_GT(summary.attr_double("wall_s"), 0.0);
  EXPECT_EQ(summary.attr_string("status"), "completed");
  // The initial build at least, and never more than one per step.
  EXPECT_GE(summary.attr_int64("list_builds"), 1);
  EXPECT_LE(summary.attr_int64("list_builds"), summary.attr_int64("steps") + 1);
  EXPECT_TRUE(f.exists("spectrum/psd_sxz"));
  const auto insitu_P = f.read<double>("analysis/k4/P");
  const auto insitu_S = f.read<double>("analysis/k4/S");
  ASSERT_EQ(insitu_P.size(), 4u);

  // The same analyses offline, from the HDF5 trajectory and from a LAMMPS dump of it.
  const fs::path a1 = tmp("a1.h5"), a2 = tmp("a2.h5"), dump = tmp("run.dump");
  ASSERT_EQ(sh("analyze " + out.string() + " -o " + a1.string()).code, 0);
  {
    io::DumpWriter w(dump.string());
    for (const auto& s : io::read_trajectory(out.string())) w.write(s, 0);
  }
  const auto d = sh("analyze " + dump.string() + " -o " + a2.string());
  ASSERT_EQ(d.code, 0) << d.out;
  for (const fs::path& p : {a1, a2}) {
    auto g = io::h5::File::open(p.string());
    const auto P = g.read<double>("analysis/k4/P");
    const auto S = g.read<double>("analysis/k4/S");
    ASSERT_EQ(P.size(), insitu_P.size()) << p;
    for (std::size_t i = 0; i < P.size(); ++i) {
      EXPECT_NEAR(P[i], insitu_P[i], 1e-12) << p << " frame " << i;
      EXPECT_NEAR(S[i], insitu_S[i], 1e-9) << p << " frame " << i;
    }
  }
}

TEST(Cli, NumericalFailureExitsWithCode3AndKeepsAReadableFile) {
  const fs::path out = tmp("blowup.h5");
  // A time step far above the contact time: particles pass through each other.
  const auto r = sh("run " + small_scene() + " --set integrator.dt=2e-3 --quiet -o " + out.string());
  ASSERT_EQ(r.code, 3) << r.out;
  EXPECT_NE(r.out.find("step"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("integrator.dt"), std::string::npos) << r.out;
  auto f = io::h5::File::open(out.string());
  EXPECT_NE(f.open_group("summary").attr_string("status").find("numerical failure"), std::string::npos);
}

TEST(Cli, AnalyzeOfADumpWrittenByLammpsMatchesInSitu) {
  // The last analysed state of a run goes through Debian's LAMMPS (read_dump, write_dump), and
  // `thicken analyze --json` of what LAMMPS wrote must give the in-situ figures.
  if (std::system("command -v lmp >/dev/null 2>&1") != 0) GTEST_SKIP() << "lmp (Debian lammps) not installed";
  const fs::path out = tmp("lmp-run.h5");
  ASSERT_EQ(sh("run " + small_scene() + " --quiet -o " + out.string()).code, 0);
  const auto frames = io::read_trajectory(out.string());
  ASSERT_FALSE(frames.empty());
  const auto& s = frames.back();
  const fs::path dir = out.parent_path();
  io::DumpWriter(tmp("ours.dump").string()).write(s, 100);
  std::ofstream(dir / "in.lmp-readback")
      << "units lj\natom_style sphere\nboundary p p p\n"
      << "region box prism 0 " << s.L[0] << " 0 " << s.L[1] << " 0 " << s.L[2] << " 0 0 0\ncreate_box 1 box\n"
      << "read_dump ours.dump 100 x y z box yes add yes\n"
      << "write_dump all custom lammps.dump id x y z modify sort id format float %.17g\n";
  const std::string cmd = "cd '" + dir.string() + "' && lmp -in in.lmp-readback -log none -screen none >/dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const auto a = sh("analyze " + (dir / "lammps.dump").string() + " --json -o " + tmp("lmp-a.h5").string());
  ASSERT_EQ(a.code, 0) << a.out;
  EXPECT_NE(a.out.find("\"frames\""), std::string::npos);
  auto in_situ = io::h5::File::open(out.string());
  auto offline = io::h5::File::open(tmp("lmp-a.h5").string());
  for (const char* k : {"k2", "k3", "k4", "k5"}) {
    const auto P = in_situ.read<double>(std::string("analysis/") + k + "/P");
    const auto S = in_situ.read<double>(std::string("analysis/") + k + "/S");
    const auto P2 = offline.read<double>(std::string("analysis/") + k + "/P");
    const auto S2 = offline.read<double>(std::string("analysis/") + k + "/S");
    ASSERT_EQ(P2.size(), 1u);
    EXPECT_NEAR(P2[0], P.back(), 1e-12) << k;
    EXPECT_NEAR(S2[0], S.back(), 1e-9) << k;
  }
}

TEST(Cli, RestartFromACheckpointContinuesBitForBit) {
  // A run to strain 0.15 leaves a checkpoint; restarting from it to 0.2 must give exactly the state
  // and the stress samples of one run straight to 0.2 (same order, springs, clock and noise).
  const std::string scene = small_scene();
  const fs::path part = tmp("part.h5"), whole = tmp("whole.h5"), rest = tmp("rest.h5");
  ASSERT_EQ(
      sh("run " + scene + " --set run.strain=0.15 --set output.checkpoint_every=0.15 --quiet -o " + part.string()).code,
      0);
  ASSERT_TRUE(fs::exists(part.string() + ".ckpt"));
  ASSERT_EQ(sh("run " + scene + " --quiet -o " + whole.string()).code, 0);
  const auto changed = sh("run " + scene + " --set contact.k0=2e5 --restart " + part.string() + ".ckpt -o " +
                          tmp("never-restart.h5").string());
  EXPECT_EQ(changed.code, 2);
  EXPECT_NE(changed.out.find("contact.k0"), std::string::npos) << changed.out;
  const auto r = sh("run " + scene + " --restart " + part.string() + ".ckpt --quiet -o " + rest.string());
  ASSERT_EQ(r.code, 0) << r.out;
  auto a = io::h5::File::open(whole.string()), b = io::h5::File::open(rest.string());
  const auto pa = a.read<double>("particles/all/position/value"), pb = b.read<double>("particles/all/position/value");
  ASSERT_FALSE(pb.empty());
  ASSERT_GE(pa.size(), pb.size());
  for (std::size_t i = 0; i < pb.size(); ++i) ASSERT_EQ(pa[pa.size() - pb.size() + i], pb[i]) << i;
  // Every stress sample is equal, the first too (the checkpoint holds the sample in progress).
  const auto sa = a.read<double>("timeseries/stress"), sb = b.read<double>("timeseries/stress");
  ASSERT_GT(sb.size(), 12u);
  for (std::size_t i = 0; i < sb.size(); ++i) ASSERT_EQ(sa[sa.size() - sb.size() + i], sb[i]) << i;

  // A checkpoint of another format (here: none, as if from before formats) is refused, not continued
  // with different noise.
  const fs::path old = tmp("old.ckpt");
  fs::copy_file(part.string() + ".ckpt", old, fs::copy_options::overwrite_existing);
  const hid_t f = H5Fopen(old.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  const hid_t g = H5Gopen2(f, "checkpoint", H5P_DEFAULT);
  ASSERT_GE(H5Adelete(g, "format"), 0);
  H5Gclose(g), H5Fclose(f);
  const auto refused = sh("run " + scene + " --restart " + old.string() + " -o " + tmp("never-old.h5").string());
  EXPECT_EQ(refused.code, 2);
  EXPECT_NE(refused.out.find("thicken checkpoint 2"), std::string::npos) << refused.out;
}

TEST(Cli, PackWritesADataFileThatBothEnginesRead) {
  const fs::path data = tmp("packed.data");
  const auto r = sh("pack --N 500 --phi 0.56 --seed 9 -o " + data.string());
  ASSERT_EQ(r.code, 0) << r.out;
  const auto d = io::read_lammps_data(data.string());
  ASSERT_EQ(d.size(), 500u);
  const double L = std::cbrt(500 * M_PI / 6 / 0.56);
  EXPECT_NEAR(d.length(0), L, 1e-12);
  double dmin = 1e9;  // brute force, minimum image
  for (std::size_t i = 0; i < d.size(); ++i)
    for (std::size_t j = i + 1; j < d.size(); ++j) {
      double s = 0;
      for (const auto* v : {&d.x, &d.y, &d.z}) {
        double c = (*v)[j] - (*v)[i];
        c -= L * std::nearbyint(c / L);
        s += c * c;
      }
      dmin = std::min(dmin, std::sqrt(s));
    }
  EXPECT_GE(dmin, 1 - 1e-3);
  EXPECT_EQ(sh("pack --phi 0.7 -o " + tmp("never.data").string()).code, 2);
  if (std::system("command -v lmp >/dev/null 2>&1") != 0) GTEST_SKIP() << "lmp (Debian lammps) not installed";
  std::ofstream(data.parent_path() / "in.readdata") << "units lj\natom_style sphere\nread_data packed.data\n"
                                                       "write_data back.data\n";
  const std::string cmd =
      "cd '" + data.parent_path().string() + "' && lmp -in in.readdata -log none -screen none >/dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  EXPECT_EQ(io::read_lammps_data((data.parent_path() / "back.data").string()).size(), 500u);
}

// What a newcomer tripped on (issue 23 item 5), each a clear line and the right exit code.
TEST(Cli, NewcomerTraps) {
  const fs::path out = tmp("traps.h5");
  fs::remove(out);
  const auto zero = sh("run " + small_scene() + " --threads 0 -o " + out.string());
  EXPECT_EQ(zero.code, 2);
  EXPECT_NE(zero.out.find("--threads: must be a whole number >= 1, got '0'"), std::string::npos) << zero.out;
  const auto ks = sh("run " + small_scene() + " --set 'analysis.k=[0,99]' -o " + out.string());
  EXPECT_EQ(ks.code, 2);
  EXPECT_NE(ks.out.find("analysis.k: entries must be contact counts from 1 to 12, got 0"), std::string::npos) << ks.out;
  const auto twice = sh("run " + small_scene() + " --set 'analysis.k=[4,4]' -o " + out.string());
  EXPECT_EQ(twice.code, 2);
  EXPECT_NE(twice.out.find("4 is listed twice"), std::string::npos) << twice.out;
  EXPECT_FALSE(fs::exists(out));
  // more threads than cores: clamped, said once
  const auto many = sh("run " + small_scene() + " --threads 64 --set run.strain=0.02 --quiet -o " + out.string());
  EXPECT_EQ(many.code, 0) << many.out;
  EXPECT_NE(many.out.find("64 threads asked (--threads)"), std::string::npos) << many.out;
  // a run that cannot average anything says so at the start
  const auto short_run = sh("run " + small_scene() + " --set run.strain=0.04 --quiet -o " + out.string());
  EXPECT_EQ(short_run.code, 0) << short_run.out;
  EXPECT_NE(short_run.out.find("run.strain = 0.04 <= run.strain_min = 0.05: no sample will be averaged"),
            std::string::npos)
      << short_run.out;
}

TEST(Cli, MoreNewcomerTraps) {
  const auto version = sh("--version");
  EXPECT_EQ(version.code, 0);
  EXPECT_EQ(version.out.rfind("thicken ", 0), 0u) << version.out;
  // a missing scene: its absolute path and the working directory
  const auto missing = sh("run no-such-scene.toml");
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.out.find("from the working directory " + fs::current_path().string()), std::string::npos)
      << missing.out;
  EXPECT_NE(missing.out.find((fs::current_path() / "no-such-scene.toml").string()), std::string::npos) << missing.out;
  // a relative --set path is the working directory's, and the message says so
  const auto init = sh("run " + small_scene() + " --set system.init=no-such.data");
  EXPECT_EQ(init.code, 2);
  EXPECT_NE(init.out.find("given with --set is relative to the working directory"), std::string::npos) << init.out;
  // R_k errors from a few snapshots: their caveat on screen, not only in the file
  const fs::path out = tmp("few.h5");
  const auto few = sh("run " + small_scene() + " -o " + out.string());
  EXPECT_EQ(few.code, 0) << few.out;
  EXPECT_NE(few.out.find("likely underestimated, analyse more snapshots"), std::string::npos) << few.out;
}

// One output, one writer; a lock left by a killed run is taken over.
TEST(Cli, ASecondRunOnALiveOutputIsRefused) {
  const fs::path out = tmp("locked.h5"), lock = tmp("locked.h5.lock");
  fs::remove(out), fs::remove(lock);
  const std::string cmd = std::string(THICKEN_BINARY_DIR) + "/thicken run " + small_scene() +
                          " --set run.strain=5 --quiet -o " + out.string() + " > /dev/null 2>&1 & echo $!";
  FILE* p = popen(cmd.c_str(), "r");
  long pid = 0;
  ASSERT_EQ(std::fscanf(p, "%ld", &pid), 1);
  pclose(p);
  for (int i = 0; i < 100 && !fs::exists(lock); ++i) usleep(50000);
  ASSERT_TRUE(fs::exists(lock));
  const auto second = sh("run " + small_scene() + " --quiet -o " + out.string());
  EXPECT_EQ(second.code, 2) << second.out;
  EXPECT_NE(second.out.find("another run (process " + std::to_string(pid) + ") is writing this output"),
            std::string::npos)
      << second.out;
  kill(static_cast<pid_t>(pid), SIGKILL);
  for (int i = 0; i < 100 && kill(static_cast<pid_t>(pid), 0) == 0; ++i) usleep(50000);
  ASSERT_TRUE(fs::exists(lock));  // stale now
  const auto third = sh("run " + small_scene() + " --set run.strain=0.02 --quiet -o " + out.string());
  EXPECT_EQ(third.code, 0) << third.out;
  EXPECT_FALSE(fs::exists(lock));
}

// A restart with nothing left to run says so.
TEST(Cli, RestartAtTheEndSaysThereIsNothingToRun) {
  const fs::path out = tmp("done.h5");
  ASSERT_EQ(sh("run " + small_scene() + " --set run.strain=0.06 --set output.checkpoint_every=0.03 --quiet -o " +
               out.string())
                .code,
            0);
  const auto r = sh("run " + small_scene() + " --set run.strain=0.06 --restart " + out.string() + ".ckpt --quiet -o " +
                    out.string());
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("nothing to run"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("particle-steps/s"), std::string::npos) << r.out;
  // Into an output that is not the run's (here: none), there is nothing to average: refused, not a
  // summary of zero samples.
  const fs::path other = tmp("done-elsewhere.h5");
  fs::remove(other);
  const auto e = sh("run " + small_scene() + " --set run.strain=0.06 --restart " + out.string() + ".ckpt --quiet -o " +
                    other.string());
  EXPECT_EQ(e.code, 2) << e.out;
  EXPECT_NE(e.out.find("the checkpoint is at the end of the run"), std::string::npos) << e.out;
  EXPECT_FALSE(fs::exists(other));
}
