// `thicken export lammps` against Debian's LAMMPS: the exported script runs, `thicken analyze` reads
// its dump, and its stress from thicken's start agrees with thicken's own run of the scene: step by
// step without noise, within the noise with it. Skipped when lmp or mpirun is not installed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "io/h5.hpp"

#include "run_thicken.hpp"

namespace fs = std::filesystem;
using namespace thicken;
using thicken::testing::sh;

namespace {

fs::path tmp(const std::string& name) { return thicken::testing::scratch_path("thicken-test-export", name); }

bool have(const char* program) {
  return std::system((std::string("command -v ") + program + " >/dev/null 2>&1").c_str()) == 0;
}

// N = 600 at phi 0.56, rate 5, dt 5e-6: 400 steps (strain 0.01), a stress sample every 10 steps, a
// dump frame every 100. The packing's closest pairs touch after about 330 steps of affine shear.
constexpr double kRate = 5.0, kPhi = 0.56, kEta0 = 1.0;
std::string scene() {
  const fs::path p = tmp("export.toml");
  std::ofstream(p) << "[system]\nN = 600\nphi = 0.56\nseed = 7\n[flow]\nrate = 5.0\n[contact]\nk0 = 1e7\n"
                   << "[integrator]\ndt = 5e-6\n[run]\nstrain = 0.01\nstrain_min = 0.0\n"
                   << "[output]\nsample_every = 0.00025\n[analysis]\nsample_every = 0.0025\n";
  return p.string();
}

// The switches that make thicken do what the exported LAMMPS script does (its comments list them).
const std::string kLikeLammps =
    " --set validation.lammps_rotation=true --set validation.unsymmetrised_xz=true"
    " --set validation.one_body_stresslet=true --set validation.gap_clamp=true --set validation.contact_point_flow=true"
    " --set lubrication.pump=lammps --set lubrication.squeeze_log=true";

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Column `col` (0 = timestep) of a fix ave/time file.
std::vector<double> ave_time_column(const fs::path& p, int col) {
  std::ifstream in(p);
  std::vector<double> out;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    double v = 0;
    for (int c = 0; c <= col; ++c) ls >> v;
    out.push_back(v);
  }
  return out;
}

std::vector<double> thicken_sxz(const fs::path& h5, const std::string& dataset = "timeseries/stress") {
  const auto s = io::h5::File::open(h5.string()).read<double>(dataset);
  std::vector<double> xz;
  for (std::size_t i = 4; i < s.size(); i += 6) xz.push_back(s[i]);
  return xz;
}

// Exports the scene into dir and runs LAMMPS there on `ranks` MPI ranks.
void export_and_run(const fs::path& dir, const std::string& sets, int ranks, const std::string& vars = "") {
  fs::remove_all(dir);
  const auto e = sh("export lammps " + scene() + sets + " -o " + dir.string());
  ASSERT_EQ(e.code, 0) << e.out;
  const std::string lmp = ranks > 1 ? "mpirun --allow-run-as-root --oversubscribe -np " + std::to_string(ranks) + " lmp"
                                    : std::string("lmp");
  const std::string cmd =
      "cd '" + dir.string() + "' && " + lmp + " -in in.lammps" + vars + " -log log.lammps -screen none > lmp.out 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd << "\n" << read_text(dir / "lmp.out");
}

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return s / v.size();
}

double sd_of_mean(const std::vector<double>& v) {
  const double m = mean(v);
  double s = 0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / (v.size() - 1) / v.size());
}

}  // namespace

TEST(ExportLammps, WritesOnlyTheTermsTheSceneAsksForAndRefusesWhatLammpsCannotExpress) {
  const fs::path dir = tmp("terms");
  fs::remove_all(dir);
  ASSERT_EQ(sh("export lammps " + scene() + " -o " + dir.string()).code, 0);
  const std::string full = read_text(dir / "in.lammps");
  for (const char* s : {"gran/hooke/history 50000000 50000000 0.0 0.0 1 0", "lubricate 1 1 1 1.0005 1.25 1 0",
                        "brownian 1 1 1 1.0005 1.25 1 ${seed} 1 0", "fix shear all deform 1 xz erate 5 remap v",
                        "newton on", "thicken: --set validation.lammps_rotation=true",
                        "thicken: --set lubrication.pump=\"lammps\"", "dump d all custom"})
    EXPECT_NE(full.find(s), std::string::npos) << s;
  EXPECT_NE(read_text(dir / "initial.data").find("Velocities"), std::string::npos);
  // With the switches on, their differences are gone from the list.
  ASSERT_EQ(sh("export lammps " + scene() + kLikeLammps + " -o " + dir.string()).code, 0);
  const std::string like = read_text(dir / "in.lammps");
  for (const char* s : {"validation.", "lubrication.pump", "lubrication.squeeze_log"})
    EXPECT_EQ(like.find(std::string("thicken: --set ") + s), std::string::npos) << s;
  // A scene without noise, lubrication or friction has no brownian, no pair modes, no friction.
  ASSERT_EQ(sh("export lammps " + scene() +
               " --set thermal.kT=0 --set lubrication.enabled=false --set contact.mu=0 -o " + dir.string())
                .code,
            0);
  const std::string bare = read_text(dir / "in.lammps");
  EXPECT_EQ(bare.find("pair_coeff * * brownian"), std::string::npos);
  EXPECT_EQ(bare.find("${seed}"), std::string::npos);
  EXPECT_NE(bare.find("lubricate 1 0 1 1.0005 1.25 0 0"), std::string::npos);  // drag only (flagHI 0)
  EXPECT_NE(bare.find("gran/hooke/history 50000000 0 0.0 0.0 0 0"), std::string::npos);
  // validation.boundary_noise is LAMMPS' newton off.
  ASSERT_EQ(sh("export lammps " + scene() + " --set validation.boundary_noise=true -o " + dir.string()).code, 0);
  EXPECT_NE(read_text(dir / "in.lammps").find("newton off"), std::string::npos);

  const fs::path never = tmp("never");
  fs::remove_all(never);
  const auto od = sh("export lammps " + scene() + " --set integrator.type=overdamped -o " + never.string());
  EXPECT_EQ(od.code, 2);
  EXPECT_NE(od.out.find("integrator.type: \"overdamped\" has no LAMMPS equivalent"), std::string::npos) << od.out;
  EXPECT_FALSE(fs::exists(never));
}

TEST(ExportLammps, FrictionalContactsAgreeStepByStepWithoutNoise) {
  // kT = 0 and no pair lubrication: the only model differences left are the time stepping and
  // LAMMPS' one-body stresslet, which lubricate's drag adds to sxz as the constant 2.5 phi eta0 rate
  // (the script's comments). thicken's run of the same scene from the same start must give the same
  // stress in every sample, and the same contacts in every dump frame.
  if (!have("lmp") || !have("mpirun")) GTEST_SKIP() << "lmp or mpirun (Debian lammps, openmpi-bin) not installed";
  const std::string sets =
      " --set thermal.kT=0 --set lubrication.enabled=false --set validation.lammps_rotation=true"
      " --set validation.unsymmetrised_xz=true";
  const fs::path dir = tmp("contacts");
  export_and_run(dir, sets, 2);
  ASSERT_EQ(sh("run " + scene() + sets + " --quiet --threads 1 -o " + (dir / "thicken.h5").string()).code, 0);
  const auto lmp = ave_time_column(dir / "stress.txt", 1);
  const auto contact = ave_time_column(dir / "stress.txt", 3);
  const auto thk = thicken_sxz(dir / "thicken.h5");
  const auto thk_contact = thicken_sxz(dir / "thicken.h5", "timeseries/stress_contact");
  const auto thk_friction = thicken_sxz(dir / "thicken.h5", "timeseries/stress_friction");
  ASSERT_EQ(lmp.size(), 40u);
  ASSERT_EQ(thk.size(), lmp.size());
  const double stresslet = 2.5 * kPhi * kEta0 * kRate;
  // The integrators differ at O(dt zeta/m) = 2.4e-5 a step; the largest measured relative difference
  // is 3e-5. A missing or mis-signed term would be off by order 1.
  int loaded = 0;
  for (std::size_t i = 0; i < lmp.size(); ++i) {
    EXPECT_NEAR(lmp[i] - stresslet, thk[i], 1e-3 * std::abs(thk[i]) + 1e-9) << "sample " << i;
    EXPECT_NEAR(contact[i], thk_contact[i] + thk_friction[i], 1e-3 * std::abs(thk[i]) + 1e-9) << "sample " << i;
    loaded += thk[i] > 1.0;
  }
  EXPECT_GE(loaded, 2) << "no contacts formed: the check compared zeros";

  // thicken analyze reads LAMMPS' dump: the same contacts at the same strains as the in-situ analysis.
  const auto a = sh("analyze " + (dir / "dump.lammpstrj").string() + " --dt 5e-6 --rate 5 -o " +
                    (dir / "lammps-analysis.h5").string());
  ASSERT_EQ(a.code, 0) << a.out;
  auto lf = io::h5::File::open((dir / "lammps-analysis.h5").string());
  auto tf = io::h5::File::open((dir / "thicken.h5").string());
  const auto ls = lf.read<double>("analysis/strain"), ts = tf.read<double>("analysis/strain");
  const auto lc = lf.read<std::int64_t>("analysis/n_contacts"), tc = tf.read<std::int64_t>("analysis/n_contacts");
  ASSERT_EQ(ls.size(), 5u);  // steps 0, 100, .., 400
  std::int64_t contacts = 0;
  for (std::size_t i = 0; i < ts.size(); ++i) {
    ASSERT_NEAR(ls[i + 1], ts[i], 1e-12);  // thicken does not analyse step 0
    EXPECT_EQ(lc[i + 1], tc[i]) << "strain " << ts[i];
    contacts += tc[i];
  }
  EXPECT_GT(contacts, 0);
}

TEST(ExportLammps, LubricatedStressAgreesStepByStepWithoutNoise) {
  // kT = 0 with lubrication, friction and every switch: thicken does what LAMMPS does, so every
  // stress sample agrees up to the time stepping (BAOAB's exact drag against nve/sphere's explicit
  // one). Without the gap clamp and the contact-point flow the engines are 3.5-5 % apart here
  // (docs/export.md), which the band below excludes.
  if (!have("lmp") || !have("mpirun")) GTEST_SKIP() << "lmp or mpirun (Debian lammps, openmpi-bin) not installed";
  const fs::path dir = tmp("lubricated");
  export_and_run(dir, kLikeLammps + " --set thermal.kT=0", 2);
  const std::string data = (dir / "initial.data").string();
  const auto thicken_run = [&](const std::string& sets, const std::string& name) {
    const fs::path h5 = dir / name;
    EXPECT_EQ(sh("run " + scene() + sets + " --set thermal.kT=0 --set system.init=" + data +
                 " --quiet --threads 1 -o " + h5.string())
                  .code,
              0);
    return thicken_sxz(h5);
  };
  const auto lmp = ave_time_column(dir / "stress.txt", 1);
  const auto like = thicken_run(kLikeLammps, "like.h5");
  const auto model_gap = thicken_run(
      kLikeLammps + " --set validation.gap_clamp=false --set validation.contact_point_flow=false", "model-gap.h5");
  ASSERT_EQ(lmp.size(), 40u);
  ASSERT_EQ(like.size(), lmp.size());
  ASSERT_EQ(model_gap.size(), lmp.size());
  double worst = 0, worst_model = 0;
  for (std::size_t i = 0; i < lmp.size(); ++i) {
    worst = std::max(worst, std::abs(like[i] / lmp[i] - 1));
    worst_model = std::max(worst_model, std::abs(model_gap[i] / lmp[i] - 1));
  }
  std::printf(
      "largest relative sxz difference to LAMMPS over 40 samples: %.2e with every switch, %.2e with "
      "model.md's gap and flow\n",
      worst, worst_model);
  EXPECT_LT(worst, 2e-3);  // measured 4.3e-4; without the two switches 4.7e-2
  EXPECT_GT(worst_model, 0.02);
}

TEST(ExportLammps, ThermalStressAgreesWithinTheNoise) {
  // The whole model with lubrication and noise, thicken set to LAMMPS' choices by every switch. The
  // noise's share, <sxz(kT = 1)> - <sxz(kT = 0)> over the 400 steps from the same start, is
  // compared: the same in both within 4 standard errors, each from the spread over independent
  // noise seeds.
  if (!have("lmp") || !have("mpirun")) GTEST_SKIP() << "lmp or mpirun (Debian lammps, openmpi-bin) not installed";
  const fs::path dir = tmp("thermal");
  export_and_run(dir / "athermal", kLikeLammps + " --set thermal.kT=0", 1);
  const std::string data = (dir / "athermal" / "initial.data").string();
  ASSERT_EQ(sh("run " + scene() + kLikeLammps + " --set thermal.kT=0 --set system.init=" + data +
               " --quiet --threads 1 -o " + (dir / "athermal.h5").string())
                .code,
            0);
  const double lmp0 = mean(ave_time_column(dir / "athermal" / "stress.txt", 1));
  const double thk0 = mean(thicken_sxz(dir / "athermal.h5"));
  std::vector<double> lmp_share, thk_share;
  for (int seed = 11; seed <= 15; ++seed) {
    const fs::path run = dir / ("seed-" + std::to_string(seed));
    export_and_run(run, kLikeLammps, 1, " -var seed " + std::to_string(seed));
    lmp_share.push_back(mean(ave_time_column(run / "stress.txt", 1)) - lmp0);
    // From LAMMPS' own data file, so that system.seed changes the noise only.
    ASSERT_EQ(sh("run " + scene() + kLikeLammps + " --set system.init=" + data + " --set system.seed=" +
                 std::to_string(seed) + " --quiet --threads 1 -o " + (run / "thicken.h5").string())
                  .code,
              0);
    thk_share.push_back(mean(thicken_sxz(run / "thicken.h5")) - thk0);
  }
  const double err = std::hypot(sd_of_mean(lmp_share), sd_of_mean(thk_share));
  std::printf(
      "noise's share of <sxz> over the first 400 steps: LAMMPS %.3f +- %.3f, thicken %.3f +- %.3f "
      "(athermal: LAMMPS %.3f, thicken %.3f)\n",
      mean(lmp_share), sd_of_mean(lmp_share), mean(thk_share), sd_of_mean(thk_share), lmp0, thk0);
  EXPECT_GT(err, 0.0);
  EXPECT_NEAR(mean(lmp_share), mean(thk_share), 4 * err);
}
