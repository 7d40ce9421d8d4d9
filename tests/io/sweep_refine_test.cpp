// [refine] (io/sweep_refine.hpp): middles of intervals, series kept apart, depth limited by rounds,
// the bound the dry run prints, and the refusals of a malformed table.
#include "io/sweep_refine.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "engine/errors.hpp"

namespace fs = std::filesystem;
using thicken::InputError;
using namespace thicken::io;

namespace {

class SweepRefineTest : public ::testing::Test {
 protected:
  fs::path dir;
  void SetUp() override {
    dir = fs::path(THICKEN_BINARY_DIR) / "test-scratch" / "sweep_refine" /
          ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(dir);
    fs::create_directories(dir);
    std::ofstream(dir / "base.toml") << "[system]\nN = 64\n[run]\nstrain = 1\n";
  }
  void TearDown() override { fs::remove_all(dir); }
  SweepSpec spec(const std::string& tables) {
    const fs::path p = dir / "s.toml";
    std::ofstream(p) << "scene = \"base.toml\"\n" << tables;
    return read_sweep(p.string());
  }
  std::string refusal(const std::string& tables) {
    try {
      spec(tables);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
};

double rate_of(const SweepPoint& p) {
  for (const auto& [k, v] : p.values)
    if (k == "flow.rate") return v;
  return -1;
}

TEST(RefineMiddle, GeometricForPositiveValuesArithmeticElseWithFewDigits) {
  EXPECT_EQ(refine_middle(1, 16), 4.0);
  EXPECT_EQ(refine_middle(4, 5), 4.47);  // sqrt(20) = 4.4721..., three digits
  EXPECT_EQ(refine_middle(-1, 1), 0.0);
  const double m = refine_middle(1, 1.0001);  // three digits would be 1: more are kept
  EXPECT_GT(m, 1.0);
  EXPECT_LT(m, 1.0001);
}

// A step in `by` between rates 4 and 8 of one series: only that interval is halved, round after
// round, and the other series (N = 128, flat) gets nothing.
TEST_F(SweepRefineTest, OnlyTheIntervalsWhereTheFigureJumpsAreHalvedUpToTheRounds) {
  const SweepSpec s = spec(
      "[grid]\nflow.rate = [1, 2, 4, 8, 16]\nsystem.N = [64, 128]\n"
      "[refine]\nkey = \"flow.rate\"\nby = \"R_4\"\nthreshold = 0.3\nrounds = 2\n");
  std::vector<SweepPoint> points = expand_sweep(s);
  const auto by = [](const SweepPoint& p) -> std::optional<double> {
    if (p.scene.system.N == 128) return 0.5;
    return rate_of(p) > 5.0 ? 1.0 : 0.0;  // the jump sits at 5
  };
  std::vector<double> added;
  for (int round = 1; round <= 4; ++round) {
    const auto more = refined_points(s, points, by);
    for (const auto& p : more) {
      EXPECT_EQ(p.scene.system.N, 64);
      EXPECT_EQ(p.depth, round);
      added.push_back(rate_of(p));
    }
    points.insert(points.end(), more.begin(), more.end());
  }
  // round 1: sqrt(32) = 5.66 between 4 and 8; round 2: between 4 and 5.66 (the jump's side)
  ASSERT_EQ(added.size(), 2u);
  EXPECT_EQ(added[0], 5.66);
  EXPECT_EQ(added[1], 4.76);  // sqrt(4 * 5.66) = 4.758...
  EXPECT_EQ(refine_bound(s, expand_sweep(s), [](const SweepPoint&) { return 1.0; }).points, 2u * 4u * 3u);
}

// per_round: of three intervals above the threshold only the two of the largest change get a point.
TEST_F(SweepRefineTest, PerRoundKeepsTheLargestChanges) {
  const SweepSpec s = spec(
      "[grid]\nflow.rate = [1, 2, 4, 8]\n"
      "[refine]\nkey = \"flow.rate\"\nby = \"R_4\"\nthreshold = 0.1\nrounds = 3\nper_round = 2\n");
  const std::map<double, double> r4 = {{1, 0.0}, {2, 0.2}, {4, 0.7}, {8, 1.0}};  // changes 0.2, 0.5, 0.3
  const auto more =
      refined_points(s, expand_sweep(s), [&](const SweepPoint& p) { return std::optional<double>(r4.at(rate_of(p))); });
  ASSERT_EQ(more.size(), 2u);
  EXPECT_EQ(rate_of(more[0]), 2.83);  // between 2 and 4, then between 4 and 8, in rate order
  EXPECT_EQ(rate_of(more[1]), 5.66);
  EXPECT_EQ(refine_bound(s, expand_sweep(s), [](const SweepPoint&) { return 1.0; }).points, 6u);  // 2 x 3 rounds
}

TEST_F(SweepRefineTest, UnfinishedNeighboursAreNotRefined) {
  const SweepSpec s =
      spec("[grid]\nflow.rate = [1, 4]\n[refine]\nkey = \"flow.rate\"\nby = \"eta_r\"\nthreshold = 1\n");
  const auto points = expand_sweep(s);
  EXPECT_TRUE(refined_points(s, points, [](const SweepPoint& p) -> std::optional<double> {
                if (rate_of(p) == 1) return 10.0;
                return std::nullopt;
              }).empty());
  const auto more =
      refined_points(s, points, [](const SweepPoint& p) { return std::optional<double>(rate_of(p) * 10); });
  ASSERT_EQ(more.size(), 1u);
  EXPECT_EQ(more[0].name, "rate-2");
}

TEST_F(SweepRefineTest, AMalformedRefineTableNamesTheKey) {
  const std::string grid = "[grid]\nflow.rate = [1, 4]\n";
  EXPECT_NE(refusal(grid + "[refine]\nkey = \"drag.eta0\"\nby = \"R_4\"\nthreshold = 0.2\n").find("refine.key"),
            std::string::npos);
  EXPECT_NE(refusal(grid + "[refine]\nkey = \"flow.rate\"\nthreshold = 0.2\n").find("refine.by"), std::string::npos);
  EXPECT_NE(refusal(grid + "[refine]\nkey = \"flow.rate\"\nby = \"R_4\"\nthreshold = -1\n").find("refine.threshold"),
            std::string::npos);
  EXPECT_NE(refusal(grid + "[refine]\nkey = \"flow.rate\"\nby = \"R_4\"\nthreshold = 0.2\nrounds = 0\n")
                .find("refine.rounds"),
            std::string::npos);
  EXPECT_NE(
      refusal(grid + "[refine]\nkey = \"flow.rate\"\nby = \"R_4\"\nthreshold = 0.2\nstep = 2\n").find("refine.step"),
      std::string::npos);
  EXPECT_EQ(refusal(grid + "[refine]\nkey = \"flow.rate\"\nby = \"R_4\"\nthreshold = 0.2\nrounds = 3\n"), "");
}

}  // namespace
