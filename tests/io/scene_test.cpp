// Scene files: round trip, --set overrides, and every bad-input case naming its key.
#include "io/scene.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <utility>

#include "engine/errors.hpp"
#include "io/scene_keys.hpp"
#include "io/sweep_file.hpp"

namespace fs = std::filesystem;
using thicken::InputError;
using thicken::Scene;
using thicken::io::load_scene;

namespace {

// A scratch folder per test, removed afterwards.
class SceneTest : public ::testing::Test {
 protected:
  fs::path dir;
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir = fs::path(THICKEN_BINARY_DIR) / "test-scratch" / "scene" / info->name();
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }

  std::string write(const std::string& name, const std::string& text) {
    const fs::path p = dir / name;
    std::ofstream(p) << text;
    return p.string();
  }
  // The InputError message of loading `text` with `overrides`; fails the test if nothing is thrown.
  std::string error_of(const std::string& text, const std::vector<std::string>& overrides = {}) {
    const std::string p = write("bad.toml", text);
    try {
      load_scene(p, overrides);
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_EQ(m.find('\n'), std::string::npos) << "not one line: " << m;
      return m;
    }
    ADD_FAILURE() << "no InputError for:\n" << text;
    return "";
  }
};

std::string flat_text(const Scene& s) {
  std::string out;
  for (const auto& [k, v] : thicken::io::scene_flat(s)) out += k + " = " + v + "\n";
  return out;
}

std::string peer_data() { return fs::path(THICKEN_SOURCE_DIR) / "scenes/peer/packed-1688.data"; }

}  // namespace

TEST_F(SceneTest, DefaultsResolveNandLandPhi) {
  const Scene s = load_scene("");
  EXPECT_EQ(s.system.N, 1688);
  EXPECT_NEAR(s.system.L, std::cbrt(1688 * std::numbers::pi / 6 / 0.56), 1e-12);
  EXPECT_DOUBLE_EQ(s.system.phi, 0.56);
}

TEST_F(SceneTest, ReadsEveryTable) {
  const std::string p = write("s.toml", R"(
[system]
N = 500
phi = 0.5
seed = 7
[flow]
rate = 2.5
[contact]
k0 = 2e6
mu = 0.5
[lubrication]
enabled = false
[integrator]
dt = 1e-5
type = "overdamped"
[analysis]
k = [1, 4, 9]
)");
  const Scene s = load_scene(p);
  EXPECT_EQ(s.system.N, 500);
  EXPECT_EQ(s.system.seed, 7u);
  EXPECT_DOUBLE_EQ(s.flow.rate, 2.5);
  EXPECT_DOUBLE_EQ(s.contact.k0, 2e6);
  EXPECT_DOUBLE_EQ(s.contact.mu, 0.5);
  EXPECT_FALSE(s.lubrication.enabled);
  EXPECT_DOUBLE_EQ(s.integrator.dt, 1e-5);
  EXPECT_EQ(s.integrator.type, "overdamped");
  EXPECT_EQ(s.analysis.k, (std::vector<int>{1, 4, 9}));
  EXPECT_EQ(s.source, p);
}

TEST_F(SceneTest, DtAutoIsZero) {
  EXPECT_EQ(load_scene(write("a.toml", "[integrator]\ndt = \"auto\"\n")).integrator.dt, 0.0);
  EXPECT_EQ(load_scene("", {"integrator.dt=auto"}).integrator.dt, 0.0);
  EXPECT_EQ(load_scene("", {"integrator.dt=3e-6"}).integrator.dt, 3e-6);
}

TEST_F(SceneTest, IntegralFloatIsAnInteger) {
  EXPECT_EQ(load_scene(write("a.toml", "[system]\nN = 1.35e4\n")).system.N, 13500);
}

TEST_F(SceneTest, RoundTripDefaults) {
  const Scene a = load_scene("");
  const Scene b = load_scene(write("resolved.toml", thicken::io::scene_to_toml(a)));
  EXPECT_EQ(flat_text(a), flat_text(b));
}

TEST_F(SceneTest, RoundTripEveryKeyChanged) {
  // A non-default value for every key, so that a key the writer forgets shows up.
  const Scene a = load_scene("", {"system.L=9.5",
                                  "system.phi=0.5",
                                  "system.seed=99",
                                  "flow.rate=0.5",
                                  "flow.stress_tau=2.5",
                                  "contact.enabled=false",
                                  "contact.k0=3e5",
                                  "contact.k=12.5",
                                  "contact.kt_ratio=0.4",
                                  "contact.mu=0.3",
                                  "contact.damping_ratio=0.6",
                                  "lubrication.enabled=false",
                                  "lubrication.delta=2e-3",
                                  "lubrication.max_gap=0.4",
                                  "lubrication.log_terms=false",
                                  "lubrication.pump=lammps",
                                  "lubrication.squeeze_log=true",
                                  "repulsion.force=3",
                                  "repulsion.length=0.02",
                                  "drag.eta0=2",
                                  "drag.rotation=zero",
                                  "thermal.kT=0.1",
                                  "thermal.lubrication_noise=false",
                                  "thermal.noise=gaussian",
                                  "integrator.type=implicit",
                                  "integrator.dt=1.5e-6",
                                  "integrator.safety=0.5",
                                  "integrator.skin=0.3",
                                  "integrator.pair_dissipation=exact",
                                  "integrator.theta=0.5",
                                  "integrator.solver=ldlt",
                                  "integrator.tolerance=1e-6",
                                  "integrator.max_iterations=77",
                                  "run.strain=7",
                                  "run.strain_min=3",
                                  "run.progress_every=2",
                                  "run.check_dt=true",
                                  "run.check_window=0.25",
                                  "run.target_error=0.05",
                                  "run.strain_window=1.5",
                                  "run.target_k=7",
                                  "output.file=\"with \\\"quotes\\\" and spaces.h5\"",
                                  "output.sample_every=0.02",
                                  "output.stress_every=3",
                                  "output.checkpoint_every=1",
                                  "output.trajectory_every=0.5",
                                  "analysis.enabled=false",
                                  "analysis.k=[1,7]",
                                  "analysis.slab_width=0.4",
                                  "analysis.criterion=wrap",
                                  "analysis.kcore=true",
                                  "analysis.sample_every=0.1",
                                  "analysis.queue=9",
                                  "analysis.welch_segment=64",
                                  "validation.lammps_rotation=true",
                                  "validation.boundary_noise=true",
                                  "validation.one_body_stresslet=true",
                                  "validation.unsymmetrised_xz=true",
                                  "validation.gap_clamp=true",
                                  "validation.contact_point_flow=true",
                                  "validation.friction_cap_with_dashpot=true"});
  const Scene defaults;
  const Scene b = load_scene(write("resolved.toml", thicken::io::scene_to_toml(a)));
  EXPECT_EQ(flat_text(a), flat_text(b));
  const auto fa = thicken::io::scene_flat(a);
  const auto fd = thicken::io::scene_flat(defaults);
  ASSERT_EQ(fa.size(), fd.size());
  for (std::size_t i = 0; i < fa.size(); ++i) {
    // N is derived from L and phi here; init has its own test (it needs a data file).
    if (fa[i].first == "system.N" || fa[i].first == "system.init") continue;
    // The percolation targets need the analysis this scene turns off: RoundTripPercolationTargets.
    if (fa[i].first.rfind("run.target_", 0) == 0 && fa[i].first != "run.target_error" && fa[i].first != "run.target_k")
      continue;
    // integrator.dt_error needs dt = auto and verlet, which this scene changes: RoundTripDtError.
    if (fa[i].first == "integrator.dt_error" || fa[i].first == "integrator.dt_settle" ||
        fa[i].first == "integrator.dt_window")
      continue;
    // Stress control refuses the rate, the implicit integrator and check_dt this scene sets:
    // RoundTripStressControl.
    if (fa[i].first == "flow.stress") continue;
    EXPECT_NE(fa[i].second, fd[i].second) << fa[i].first << " not changed by the test";
  }
  EXPECT_EQ(b.output.file, "with \"quotes\" and spaces.h5");
  EXPECT_EQ(b.system.L, 9.5);
  EXPECT_EQ(b.system.N, std::llround(0.5 * 9.5 * 9.5 * 9.5 * 6 / std::numbers::pi));
}

TEST_F(SceneTest, RoundTripStressControl) {
  // The rate is the response: the resolved scene stores rate = 0, and reads back the same (a
  // rate of 0 beside the stress is not a second control).
  const Scene a = load_scene("", {"flow.stress=12.5", "flow.stress_tau=0.5", "contact.k=1e4"});
  EXPECT_EQ(a.flow.rate, 0.0);
  EXPECT_EQ(a.flow.stress, 12.5);
  const Scene b = load_scene(write("stress.toml", thicken::io::scene_to_toml(a)));
  EXPECT_EQ(flat_text(a), flat_text(b));
  EXPECT_THROW(load_scene("", {"flow.stress=12.5", "flow.rate=2", "contact.k=1e4"}), InputError);
}

TEST_F(SceneTest, RoundTripPercolationTargets) {
  const Scene a = load_scene(
      "", {"run.target_R_error=0.05", "run.target_P_error=0.02", "run.target_S_error=0.1", "run.target_k=3"});
  const Scene b = load_scene(write("targets.toml", thicken::io::scene_to_toml(a)));
  EXPECT_EQ(b.run.target_R_error, 0.05);
  EXPECT_EQ(b.run.target_P_error, 0.02);
  EXPECT_EQ(b.run.target_S_error, 0.1);
  EXPECT_EQ(b.run.target_k, 3);
}

TEST_F(SceneTest, RoundTripDtError) {
  const Scene a = load_scene("", {"integrator.dt_error=0.3", "integrator.dt_settle=0.7", "integrator.dt_window=0.1"});
  const Scene defaults;
  EXPECT_NE(a.integrator.dt_error, defaults.integrator.dt_error);
  EXPECT_NE(a.integrator.dt_settle, defaults.integrator.dt_settle);
  EXPECT_NE(a.integrator.dt_window, defaults.integrator.dt_window);
  const Scene b = load_scene(write("dt_error.toml", thicken::io::scene_to_toml(a)));
  EXPECT_EQ(flat_text(a), flat_text(b));
  EXPECT_EQ(b.integrator.dt_error, 0.3);
  EXPECT_EQ(b.integrator.dt_settle, 0.7);
  EXPECT_EQ(b.integrator.dt_window, 0.1);
}

TEST_F(SceneTest, EveryKeyIsInTheFlatList) {
  const auto flat = thicken::io::scene_flat(Scene{});
  EXPECT_EQ(flat.size(), thicken::io::scene_keys().size());
  EXPECT_EQ(flat.front().first, "system.N");
}

TEST_F(SceneTest, OverridesApplyAfterTheFile) {
  const std::string p = write("s.toml", "[flow]\nrate = 1.0\n[output]\nfile = \"a.h5\"\n");
  const Scene s = load_scene(p, {"flow.rate=3", "output.file=b.h5", "lubrication.enabled=false", "analysis.k=[2,3,4]",
                                 "system.init='pack'", "thermal.kT = 0"});
  EXPECT_DOUBLE_EQ(s.flow.rate, 3.0);
  EXPECT_EQ(s.output.file, "b.h5");
  EXPECT_FALSE(s.lubrication.enabled);
  EXPECT_EQ(s.analysis.k, (std::vector<int>{2, 3, 4}));
  EXPECT_EQ(s.thermal.kT, 0.0);
  EXPECT_EQ(load_scene("", {"analysis.k=4"}).analysis.k, (std::vector<int>{4}));
  EXPECT_EQ(load_scene("", {"output.file=123"}).output.file, "123");
}

TEST_F(SceneTest, SizeFromNorLorBoth) {
  const Scene byL = load_scene("", {"system.L=11.64"});  // N from phi = 0.56
  EXPECT_EQ(byL.system.N, std::llround(0.56 * std::pow(11.64, 3) * 6 / std::numbers::pi));
  EXPECT_NEAR(byL.system.phi, byL.system.N * std::numbers::pi / 6 / std::pow(11.64, 3), 1e-15);
  const Scene both = load_scene("", {"system.N=1688", "system.L=11.64"});
  EXPECT_NEAR(both.system.phi, 1688 * std::numbers::pi / 6 / std::pow(11.64, 3), 1e-15);
  EXPECT_NE(error_of("[system]\nN = 1688\nL = 11.64\nphi = 0.5\n").find("system.phi"), std::string::npos);
}

TEST_F(SceneTest, InitFileGivesNandLAndResolvesRelativeToTheScene) {
  fs::create_directories(dir / "sub");
  fs::copy_file(peer_data(), dir / "sub" / "p.data");
  const Scene s = load_scene(write("s.toml", "[system]\ninit = \"sub/p.data\"\n"));
  EXPECT_EQ(s.system.N, 1688);
  EXPECT_DOUBLE_EQ(s.system.L, 11.64);
  EXPECT_EQ(s.system.init, (dir / "sub" / "p.data").string());
  EXPECT_NEAR(s.system.phi, 1688 * std::numbers::pi / 6 / std::pow(11.64, 3), 1e-15);
  const Scene b = load_scene(write("resolved.toml", thicken::io::scene_to_toml(s)));
  EXPECT_EQ(flat_text(s), flat_text(b));
  const std::string m = error_of("[system]\ninit = \"sub/p.data\"\nN = 1000\n");
  EXPECT_NE(m.find("system.N"), std::string::npos) << m;
}

// --- bad input: every case names its key ------------------------------------------------------

struct BadCase {
  const char* toml;
  const char* key;  // must appear in the message
};

TEST_F(SceneTest, BadValuesNameTheirKey) {
  const BadCase cases[] = {
      {"[system]\nphi = 0\n", "system.phi"},
      {"[system]\nphi = 0.65\n", "system.phi"},
      {"[system]\nphi = -0.1\n", "system.phi"},
      {"[system]\nN = 0\n", "system.N"},
      {"[system]\nN = 10\n", "system.N"},             // box smaller than twice the range
      {"[system]\nL = 2.5\n", "system.L"},            // ditto, L given
      {"[system]\nN = 1000000000000\n", "system.N"},  // memory
      {"[system]\nseed = -1\n", "system.seed"},
      {"[system]\nseed = 4294967296\n", "system.seed"},  // 2^32: the noise key holds 32 bits
      {"[system]\ninit = \"nowhere.data\"\n", "system.init"},
      {"[flow]\nrate = -1\n", "flow.rate"},
      {"[contact]\nk0 = 0\n", "contact.k0"},
      {"[contact]\nk0 = -5\n", "contact.k0"},
      {"[flow]\nrate = 0\n", "contact.k"},
      {"[contact]\nmu = -1\n", "contact.mu"},
      {"[contact]\nkt_ratio = -1\n", "contact.kt_ratio"},
      {"[contact]\ndamping_ratio = -0.5\n", "contact.damping_ratio"},
      {"[lubrication]\ndelta = 0\n", "lubrication.delta"},
      {"[lubrication]\nmax_gap = 0\n", "lubrication.max_gap"},
      {"[lubrication]\nmax_gap = 1.0\n", "lubrication.max_gap"},
      {"[lubrication]\npump = \"big\"\n", "lubrication.pump"},
      {"[drag]\neta0 = -1\n", "drag.eta0"},
      {"[drag]\nrotation = \"spin\"\n", "drag.rotation"},
      {"[thermal]\nkT = -1\n", "thermal.kT"},
      {"[thermal]\nnoise = \"pink\"\n", "thermal.noise"},
      {"[integrator]\ndt = -1e-6\n", "integrator.dt"},
      {"[integrator]\ndt = \"fast\"\n", "integrator.dt"},
      {"[integrator]\nsafety = 0\n", "integrator.safety"},
      {"[integrator]\nsafety = 1.5\n", "integrator.safety"},
      {"[integrator]\ntype = \"euler\"\n", "integrator.type"},
      {"[run]\nstrain = 0\n", "run.strain"},
      {"[output]\nsample_every = 0\n", "output.sample_every"},
      {"[analysis]\nk = [2, -1]\n", "analysis.k"},
      {"[analysis]\nk = [0, 99]\n", "analysis.k"},
      {"[analysis]\nk = [4, 13]\n", "analysis.k"},
      {"[analysis]\nk = [4, 4]\n", "analysis.k"},
      {"[analysis]\ncriterion = \"span\"\n", "analysis.criterion"},
      // wrong types
      {"[system]\nN = \"many\"\n", "system.N"},
      {"[system]\nN = 10.5\n", "system.N"},
      {"[flow]\nrate = \"fast\"\n", "flow.rate"},
      {"[contact]\nenabled = 1\n", "contact.enabled"},
      {"[analysis]\nk = [2, \"x\"]\n", "analysis.k"},
      {"[output]\nfile = 3\n", "output.file"},
      {"system = 3\n", "system"},
  };
  for (const auto& c : cases) {
    const std::string m = error_of(c.toml);
    EXPECT_NE(m.find(std::string(c.key) + ":"), std::string::npos) << c.toml << " -> " << m;
    EXPECT_NE(m.find("bad.toml"), std::string::npos) << m;
  }
}

TEST_F(SceneTest, ErrorPointsAtLineAndColumn) {
  const std::string m = error_of("[system]\nN = 100\n\n[flow]\n  rate = -2\n");
  EXPECT_NE(m.find("bad.toml:5:10: flow.rate: must be >= 0"), std::string::npos) << m;
}

TEST_F(SceneTest, UnknownKeySuggestsTheNearest) {
  std::string m = error_of("[contact]\nkO = 1e7\n");
  EXPECT_NE(m.find("bad.toml:2:1: contact.kO: unknown key 'contact.kO'; did you mean 'contact.k0'?"), std::string::npos)
      << m;
  m = error_of("[lubrication]\nmaxgap = 0.4\n");
  EXPECT_NE(m.find("did you mean 'lubrication.max_gap'?"), std::string::npos) << m;
  m = error_of("[sytem]\nN = 5\n");
  EXPECT_NE(m.find("unknown table 'sytem'; did you mean 'system'?"), std::string::npos) << m;
  m = error_of("N = 5\n");
  EXPECT_NE(m.find("did you mean 'system.N'?"), std::string::npos) << m;
  m = error_of("[flow]\nvelocity_profile = 1\n");
  EXPECT_NE(m.find("flow.velocity_profile: unknown key"), std::string::npos) << m;
  EXPECT_NE(m.find("rate"), std::string::npos) << m;  // lists the table's keys instead
}

TEST_F(SceneTest, BadOverrides) {
  auto err = [](const std::vector<std::string>& o) -> std::string {
    try {
      load_scene("", o);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  std::string m = err({"contact.kO=5"});
  EXPECT_NE(m.find("--set contact.kO=5: contact.kO: unknown key 'contact.kO'; did you mean 'contact.k0'?"),
            std::string::npos)
      << m;
  m = err({"flow.rate"});
  EXPECT_NE(m.find("expected --set table.key=value"), std::string::npos) << m;
  m = err({"flow.rate=abc"});
  EXPECT_NE(m.find("flow.rate: expected a number"), std::string::npos) << m;
  m = err({"system.phi=0.7"});
  EXPECT_NE(m.find("--set system.phi=0.7: system.phi:"), std::string::npos) << m;
}

TEST_F(SceneTest, FileErrors) {
  try {
    load_scene((dir / "missing.toml").string());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("missing.toml: scene file not found"), std::string::npos) << e.what();
  }
  const std::string m = error_of("[system]\nN = = 3\n");
  EXPECT_NE(m.find("bad.toml:2:"), std::string::npos) << m;
  EXPECT_NE(m.find("TOML syntax error"), std::string::npos) << m;
}

TEST_F(SceneTest, DocsMentionEveryKey) {
  std::ifstream in(fs::path(THICKEN_SOURCE_DIR) / "docs" / "scenes.md");
  ASSERT_TRUE(in) << "docs/scenes.md missing";
  const std::string doc((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const auto& k : thicken::io::scene_keys())
    EXPECT_NE(doc.find("`" + k.name() + "`"), std::string::npos) << k.name() << " not in docs/scenes.md";
}

TEST_F(SceneTest, ShippedScenesLoad) {
  for (const char* name : {"quick", "stress-controlled", "paper-1688", "paper-13500", "paper-45563", "peer-1688"}) {
    const fs::path p = fs::path(THICKEN_SOURCE_DIR) / "scenes" / (std::string(name) + ".toml");
    EXPECT_NO_THROW(load_scene(p.string())) << p;
  }
  const fs::path scenes = fs::path(THICKEN_SOURCE_DIR) / "scenes";
  EXPECT_EQ(load_scene((scenes / "paper-13500.toml").string()).system.N, 13500);
  EXPECT_EQ(load_scene((scenes / "paper-45563.toml").string()).system.N, 45563);
  EXPECT_DOUBLE_EQ(load_scene((scenes / "paper-45563.toml").string()).system.L, 34.92);
}

// The paper's scenes, the two study sweeps and the time-scale sweep share the model chosen in
// docs/science.md ("The choice"): delta = 1e-3 and a critical contact dashpot. The default scene
// keeps model.md's lubrication-only contacts.
TEST_F(SceneTest, PaperScenesAndStudySweepsShareTheChosenModel) {
  const fs::path scenes = fs::path(THICKEN_SOURCE_DIR) / "scenes";
  const Scene quick = load_scene((scenes / "quick.toml").string());
  EXPECT_DOUBLE_EQ(quick.lubrication.delta, 1e-3);
  EXPECT_DOUBLE_EQ(quick.contact.damping_ratio, 0.0);
  auto expect_chosen = [](const Scene& s, const std::string& what) {
    EXPECT_DOUBLE_EQ(s.lubrication.delta, 1e-3) << what;
    EXPECT_DOUBLE_EQ(s.contact.damping_ratio, 1.0) << what;
  };
  for (const char* name : {"paper-1688", "paper-13500", "paper-45563"})
    expect_chosen(load_scene((scenes / (std::string(name) + ".toml")).string()), name);
  const std::pair<const char*, std::size_t> sweeps[] = {
      {"laptop/dst-transition.toml", 13}, {"paper/rigidity-percolation.toml", 25}, {"science/time-scales.toml", 36}};
  for (const auto& [file, n] : sweeps) {
    const auto points = thicken::io::expand_sweep(thicken::io::read_sweep((scenes / file).string()));
    ASSERT_EQ(points.size(), n) << file;
    for (const auto& p : points) expect_chosen(p.scene, std::string(file) + " " + p.name);
  }
  // The paper's sizes: the sweep's largest is the paper's 45563 at phi = 0.56.
  const auto paper =
      thicken::io::expand_sweep(thicken::io::read_sweep((scenes / "paper/rigidity-percolation.toml").string()));
  EXPECT_EQ(paper.back().scene.system.N, 45563);
}
