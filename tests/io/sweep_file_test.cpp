// Sweep files: [zip] series with [grid], and point names that hold every value exactly.
#include "io/sweep_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "engine/errors.hpp"

namespace fs = std::filesystem;
using thicken::InputError;
using thicken::io::expand_sweep;
using thicken::io::read_sweep;

namespace {

class SweepFile : public ::testing::Test {
 protected:
  fs::path dir;
  void SetUp() override {
    dir = fs::path(THICKEN_BINARY_DIR) / "test-scratch" / "sweep_file" /
          ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(dir);
    fs::create_directories(dir);
    std::ofstream(dir / "base.toml") << "[system]\nN = 64\n[run]\nstrain = 1\n";
  }
  void TearDown() override { fs::remove_all(dir); }
  std::string sweep(const std::string& tables) {
    const fs::path p = dir / "s.toml";
    std::ofstream(p) << "scene = \"base.toml\"\n" << tables;
    return p.string();
  }
  // The InputError's text, or "" when the sweep expands.
  std::string refusal(const std::string& tables) {
    try {
      expand_sweep(read_sweep(sweep(tables)));
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
};

}  // namespace

TEST_F(SweepFile, ZipEntriesVaryTogetherEachWithEveryGridPoint) {
  const auto points = expand_sweep(
      read_sweep(sweep("[zip]\ndrag.eta0 = [1, 10]\ncontact.k0 = [1e7, 1e8]\n[grid]\nflow.rate = [2, 20]\n")));
  ASSERT_EQ(points.size(), 4u);
  // zip keys sorted (k0 before eta0), the zip slowest
  EXPECT_EQ(points[0].name, "k0-1e+07_eta0-1_rate-2");
  EXPECT_EQ(points[1].name, "k0-1e+07_eta0-1_rate-20");
  EXPECT_EQ(points[3].name, "k0-1e+08_eta0-10_rate-20");
  EXPECT_DOUBLE_EQ(points[3].scene.drag.eta0, 10);
  EXPECT_DOUBLE_EQ(points[3].scene.contact.k0, 1e8);
  EXPECT_DOUBLE_EQ(points[3].scene.flow.rate, 20);
  ASSERT_EQ(points[3].values.size(), 3u);
  // a zip alone is a sweep of explicit points
  EXPECT_EQ(expand_sweep(read_sweep(sweep("[zip]\nflow.rate = [2, 3, 5]\n"))).size(), 3u);
}

TEST_F(SweepFile, NamesKeepEveryValueExactly) {
  // %g would name both seeds seed-1e+06 and both rates rate-2.
  const auto seeds = expand_sweep(read_sweep(sweep("[grid]\nsystem.seed = [1000001, 1000002]\n")));
  ASSERT_EQ(seeds.size(), 2u);
  EXPECT_EQ(seeds[0].name, "seed-1000001");
  EXPECT_EQ(seeds[1].name, "seed-1000002");
  const auto rates = expand_sweep(read_sweep(sweep("[grid]\nflow.rate = [2, 2.0000001, 0.0003]\n")));
  EXPECT_EQ(rates[0].name, "rate-2");
  EXPECT_EQ(rates[1].name, "rate-2.0000001");
  EXPECT_EQ(rates[2].name, "rate-0.0003");  // values %g holds exactly keep their %g name
}

TEST_F(SweepFile, BadZipsNameTheKey) {
  EXPECT_NE(refusal("[zip]\ndrag.eta0 = [1, 10]\ncontact.k0 = [1e7]\n").find("zip.drag.eta0: has 2 values"),
            std::string::npos);
  EXPECT_NE(refusal("[zip]\ndrag.eta0 = [1, 1]\ncontact.k0 = [1e7, 1e7]\n").find("zip: entry 2 is listed twice"),
            std::string::npos);
  EXPECT_NE(refusal("[zip]\nflow.rate = [1, 2]\n[grid]\nflow.rate = [3]\n").find("grid.flow.rate: is also in [zip]"),
            std::string::npos);
  EXPECT_NE(refusal("[zip]\nflow.rate = [1, nan]\n").find("zip.flow.rate: every value must be a finite number"),
            std::string::npos);
  EXPECT_NE(refusal("zip = 3\n").find("zip: expected a table"), std::string::npos);
  EXPECT_NE(refusal("[set]\nrun.strain = 2\n").find("grid: required"), std::string::npos);
  // tables without a key in them vary nothing
  EXPECT_NE(refusal("[zip.flow]\n").find("zip: expected a table"), std::string::npos);
  EXPECT_NE(refusal("[grid.flow]\n").find("grid: required"), std::string::npos);
}

// issue 32, verified again: a subnormal value has a name (stod threw on its %g text: "thicken:
// stod"), a key given as a quoted key and in a table is refused, and a [set] string keeps its quote.
TEST_F(SweepFile, HostileValuesAndKeys) {
  const auto mus = expand_sweep(read_sweep(sweep("[grid]\ncontact.mu = [0, 1e-320]\n")));
  ASSERT_EQ(mus.size(), 2u);
  EXPECT_EQ(mus[0].name, "mu-0");
  EXPECT_EQ(mus[1].name, "mu-9.99989e-321");  // %g text that reads back as the same subnormal
  EXPECT_NE(refusal("[grid]\n\"flow.rate\" = [1, 2]\n[grid.flow]\nrate = [3]\n").find("grid.flow.rate: given twice"),
            std::string::npos);
  EXPECT_NE(refusal("[set]\n\"run.strain\" = 1\n[set.run]\nstrain = 2\n[grid]\nflow.rate = [1]\n")
                .find("set.run.strain: given twice"),
            std::string::npos);
  const auto spec = read_sweep(sweep("[set]\n\"output.file\" = \"a\\\" #b\"\n[grid]\nflow.rate = [1]\n"));
  ASSERT_EQ(spec.sets.size(), 1u);
  EXPECT_EQ(spec.sets[0], "output.file=\"a\\\" #b\"");
  EXPECT_EQ(expand_sweep(spec)[0].scene.output.file, "a\" #b");
}
