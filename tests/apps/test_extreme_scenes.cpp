// The stiff and extreme scene suite (issue 5 section 3), short. Every case that the engine is built
// to run must run: exit 0, no NaN or Inf, stress finite, and the overlap below the blow-up guard's
// 0.25 d, or below the paper's 3 % where the scene keeps the paper's stiff contacts (Case::bound).
// Only the case near random close packing may instead stop with exit code 3 and a diagnostic naming
// the step and strain, with a readable output file.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "io/h5.hpp"
#include "run_thicken.hpp"

namespace fs = std::filesystem;
using namespace thicken;

namespace {

// The paper's bound on the overlap (model.md §0: "overlaps observed < 3 %"), held where a scene
// keeps contacts as stiff as the paper's (k0 >= 1e7 at rate 5, or stiffer relative to the stress).
constexpr double kPaperOverlap = 0.03;
// The engine's blow-up guard (docs/numerics.md): beyond it a run stops with exit 3.
constexpr double kGuardOverlap = 0.25;

struct Case {
  const char* name;
  std::string sets;              // --set arguments on top of the base scene
  bool must_run = true;          // exit 0 required; false: exit 3 (clean stop) is accepted too
  double bound = kPaperOverlap;  // the largest overlap (in d) a completed run may reach
};

fs::path dir() {
  const fs::path d = thicken::testing::scratch_folder("thicken-test-extreme");
  fs::create_directories(d);
  return d;
}

// 200 particles in 100 pairs overlapping by 10 % of d, in a dilute box of edge 10.
std::string overlapping_data_file() {
  const fs::path p = dir() / "overlap10.data";
  std::ofstream f(p);
  f << "overlapping pairs\n\n200 atoms\n1 atom types\n\n0 10 xlo xhi\n0 10 ylo yhi\n0 10 zlo zhi\n\nAtoms # sphere\n\n";
  std::mt19937_64 rng(5);
  std::normal_distribution<double> g;
  int id = 1;
  for (int a = 0; a < 5; ++a)
    for (int b = 0; b < 5; ++b)
      for (int c = 0; c < 4; ++c) {
        double n[3] = {g(rng), g(rng), g(rng)};
        const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        const double ctr[3] = {2.0 * a + 1.0, 2.0 * b + 1.0, 2.5 * c + 1.25};
        for (double side : {-0.45, 0.45}) {
          f << id++ << " 1 1 1.909859";
          for (int d = 0; d < 3; ++d) f << " " << ctr[d] + side * n[d] / len;
          f << "\n";
        }
      }
  return p.string();
}

int run(const std::string& args, std::string& out) {
  const std::string cmd = std::string(THICKEN_BINARY_DIR) + "/thicken run " + args + " --quiet 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  char buf[4096];
  while (std::size_t n = std::fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  const int status = pclose(p);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

class ExtremeScene : public ::testing::TestWithParam<Case> {};

}  // namespace

TEST_P(ExtremeScene, RunsStablyOrFailsCleanly) {
  const Case& c = GetParam();
  const fs::path scene = dir() / "base.toml";
  std::ofstream(scene) << "[system]\nN = 400\nphi = 0.5\nseed = 2\n[flow]\nrate = 5.0\n"
                       << "[run]\nstrain = 0.02\nstrain_min = 0.0\n[output]\nsample_every = 0.002\n"
                       << "[analysis]\nsample_every = 0.01\n";
  const fs::path out = dir() / (std::string(c.name) + ".h5");
  std::string text;
  const int code = run(scene.string() + " " + c.sets + " -o " + out.string(), text);
  if (c.must_run) {
    ASSERT_EQ(code, 0) << c.name << " must run: " << text;
  } else {
    ASSERT_TRUE(code == 0 || code == 3) << c.name << " exited " << code << ": " << text;
  }
  auto f = io::h5::File::open(out.string());
  const auto status = f.open_group("summary").attr_string("status");
  RecordProperty("exit_code", code);
  if (code == 3) {
    std::printf("%s: stopped cleanly: %s\n", c.name, text.c_str());
    EXPECT_NE(text.find("step"), std::string::npos) << text;
    EXPECT_NE(text.find("strain"), std::string::npos) << text;
    EXPECT_NE(status.find("numerical failure"), std::string::npos);
    return;
  }
  EXPECT_EQ(status, "completed");
  const auto stress = f.read<double>("timeseries/stress");
  const auto overlap = f.read<double>("timeseries/max_overlap");  // the largest of every step in a sample
  ASSERT_FALSE(stress.empty()) << c.name;
  ASSERT_FALSE(overlap.empty()) << c.name;
  for (double s : stress) ASSERT_TRUE(std::isfinite(s)) << c.name;
  for (double o : overlap) ASSERT_LT(o, c.bound) << c.name << ": overlap beyond " << c.bound << " d";
  EXPECT_LE(f.open_group("summary").attr_double("max_overlap"), c.bound) << c.name;
}

INSTANTIATE_TEST_SUITE_P(
    Suite, ExtremeScene,
    ::testing::Values(
        // Softer, or faster at the same k0, or at the thermal scale of a soft contact: overlaps
        // legitimately larger than the paper's, bounded by the guard. Measured (validation/extreme/
        // results.md, strains 0.3-40): soft 0.024, fast 0.033, slow (thermal, sqrt(kT/k) = 0.01)
        // 0.024 here; the overdamped Brownian case has sqrt(kT/k) = 0.032.
        Case{"soft_k0_1e5", "--set contact.k0=1e5", true, kGuardOverlap},
        Case{"stiff_k0_1e9", "--set contact.k0=1e9 --set run.strain=0.005"},
        Case{"slow_rate_1e-3",
             "--set flow.rate=1e-3 --set run.strain=1e-4 --set output.sample_every=1e-5 "
             "--set analysis.sample_every=5e-5",
             true, kGuardOverlap},
        Case{"fast_rate_1e3", "--set flow.rate=1e3 --set run.strain=0.1 --set output.sample_every=0.01", true,
             kGuardOverlap},
        Case{"dilute_phi_0.05", "--set system.phi=0.05"},
        // Near random close packing the contacts carry the whole stress: overlaps reach 0.17 d in
        // 1.5 strains of the long suite, close to the guard, so a clean stop is accepted.
        Case{"dense_phi_0.62", "--set system.phi=0.62", false, kGuardOverlap},
        Case{"thin_eta0_0.01", "--set drag.eta0=0.01"},
        Case{"thick_eta0_100",
             "--set drag.eta0=100 --set run.strain=0.002 --set output.sample_every=2e-4 "
             "--set analysis.sample_every=1e-3"},
        Case{"athermal", "--set thermal.kT=0"},
        // k = 5e4: thermal overlaps sqrt(kT/k) = 0.0045, the 3 % bound is 6.7 of those.
        Case{"pure_brownian",
             "--set flow.rate=0 --set contact.k=5e4 --set run.strain=0.05 "
             "--set output.sample_every=0.005"},
        Case{"frictionless", "--set contact.mu=0"}, Case{"mu_10", "--set contact.mu=10"},
        Case{"two_particles", "--set system.N=2 --set system.phi=0.001"},
        Case{"implicit_stiff_k0_1e9", "--set integrator.type=implicit --set contact.k0=1e9 --set run.strain=0.005"},
        Case{"implicit_thick_eta0_100",
             "--set integrator.type=implicit --set drag.eta0=100 --set run.strain=0.002 "
             "--set output.sample_every=2e-4 --set analysis.sample_every=1e-3"},
        Case{"overdamped_low_stokes",
             "--set integrator.type=overdamped --set drag.eta0=100 --set flow.rate=0.5 "
             "--set contact.k0=1e6 --set thermal.lubrication_noise=true "
             "--set run.strain=0.002 --set output.sample_every=2e-4 --set analysis.sample_every=1e-3"},
        Case{"overdamped_pure_brownian",
             "--set integrator.type=overdamped --set flow.rate=0 --set contact.k=1e3 "
             "--set run.strain=0.02 --set output.sample_every=0.002",
             true, kGuardOverlap},
        // Starts at 10 % overlaps, which the contacts push apart: the bound is the start's (0.1 d, the
        // positions written with 6 digits).
        Case{"overlaps_10_percent",
             "--set system.N=200 --set system.phi=0.10471975511965977 --set system.init=\\\"" +
                 overlapping_data_file() + "\\\"",
             true, 0.1005}),
    [](const ::testing::TestParamInfo<Case>& info) {
      std::string s = info.param.name;
      for (char& ch : s)
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
      return s;
    });
