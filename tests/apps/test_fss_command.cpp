// thicken fss on a sweep table with a known answer: rows drawn from chosen scaling functions
// (R: critical rate 2, nu 0.8, binomial in 2500 independent snapshots; P ~ L^-0.5, S ~ L^2.0,
// S_max ~ L^2.2 about it, 2 % noise, so that 2 beta/nu + gamma/nu = 3), written by the sweep's own
// table writer; the command must give them back within 3 of its errors, print the hyperscaling
// check and the spreads, and resample blocks of the points' snapshot series where their files are
// beside the table.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include "io/h5.hpp"
#include "io/sweep_summary.hpp"
#include "json_field.hpp"
#include "run_thicken.hpp"

namespace thicken {
namespace {

namespace fs = std::filesystem;

constexpr double kRateC = 2.0, kNu = 0.8;
constexpr int kSnapshots = 2500;

double x_of(double rate, double L) { return (rate - kRateC) * std::pow(L, 1 / kNu); }

// The table of 3 sizes x 21 rates; with `files`, each point's output with its series too.
void write_sweep(const fs::path& dir, bool files) {
  fs::create_directories(dir);
  std::mt19937_64 rng(5);
  std::normal_distribution<double> g;
  std::vector<io::SweepRow> rows;
  for (const double L : {8.0, 16.0, 32.0}) {
    for (int i = 0; i <= 20; ++i) {
      const double rate = 1.9 + 0.2 * i / 20.0, x = x_of(rate, L), bump = 1.0 / (1.0 + x * x);
      const double p = 0.5 * (1 + std::tanh(x));
      io::SweepRow r;
      r.name = "point-" + std::to_string(rows.size());
      r.status = "ok";
      r.values = {{"flow.rate", rate}};
      std::vector<double> R(kSnapshots);
      std::bernoulli_distribution b(p);
      for (auto& v : R) v = b(rng);
      double mean = 0;
      for (const double v : R) mean += v / kSnapshots;
      r.figures.emplace_back("R_4", mean);
      r.figures.emplace_back("R_4_error", std::sqrt(mean * (1 - mean) / kSnapshots));
      r.figures.emplace_back("R_4_n_eff", kSnapshots);
      auto put = [&](const std::string& name, double v, double e) {
        r.figures.emplace_back(name, v + e * g(rng));
        r.figures.emplace_back(name + "_error", e);
      };
      const double P = std::pow(L, -0.5) * (1 + std::tanh(x)), S = std::pow(L, 2.0) * bump;
      const double M = std::pow(L, 2.2) * bump;
      put("P_4", P, 0.02 * P + 1e-4), put("S_4", S, 0.02 * S), put("S_max_4", M, 0.02 * M);
      r.figures.emplace_back("L", L);
      if (files) {  // the snapshots as a run writes them: P, S and S_max about their means
        auto f = io::h5::File::create((dir / (r.name + ".h5")).string());
        auto an = f.group("analysis");
        an.set_attr("strain_min", -1.0);
        std::vector<double> strain(kSnapshots), Ps(kSnapshots), Ss(kSnapshots, S), Ms(kSnapshots, M);
        std::vector<std::uint8_t> perc(kSnapshots);
        for (int s = 0; s < kSnapshots; ++s) strain[s] = s, perc[s] = R[s] > 0, Ps[s] = P * R[s] / std::max(mean, 1e-9);
        an.create_dataset<double>("strain").append(strain);
        auto k4 = an.group("k4");
        k4.create_dataset<std::uint8_t>("percolating").append(perc);
        k4.create_dataset<double>("P").append(Ps);
        k4.create_dataset<double>("S").append(Ss);
        k4.create_dataset<double>("S_max").append(Ms);
        k4.set_attr("R_block", std::int64_t{1});
        f.close();
      }
      rows.push_back(r);
    }
  }
  io::write_sweep_table(rows, (dir / "summary.csv").string(), (dir / "summary.h5").string());
}

// thicken fss on dir's table with 40 replicas: its exit, text and fss-k4.json.
struct Fss {
  testing::Result run;
  std::string json;
};
Fss run_fss(const fs::path& dir, const std::string& extra = "") {
  Fss f{testing::sh("fss " + (dir / "summary.h5").string() + " --bootstrap 40" + extra), ""};
  std::ifstream in(dir / "fss-k4.json");
  f.json.assign(std::istreambuf_iterator<char>(in), {});
  return f;
}

TEST(FssCommand, RecoversTheExponentsOfASyntheticSweepWithTheHyperscalingSum) {
  const fs::path dir = testing::scratch_path("thicken-test-fss", "sweep");
  write_sweep(dir, false);
  const Fss f = run_fss(dir);  // not a structured binding: clang 14 cannot capture one in a lambda
  const auto& out = f.run;
  const std::string& json = f.json;
  ASSERT_EQ(out.code, 0) << out.out;
  const auto near = [&](const std::string& key, double truth) {
    const double v = testing::json_field(json, key), e = testing::json_field(json, key + "_error");
    EXPECT_GT(e, 0) << key;
    EXPECT_LE(testing::json_field(json, key + "_lo"), testing::json_field(json, key + "_hi")) << key;
    EXPECT_NEAR(v, truth, 3 * e) << key << "\n" << out.out;
  };
  near("rate_c", kRateC);
  near("nu", kNu);
  near("a_P_", 0.5 * -1.0);  // y = L^(-a) P collapses at a = -beta/nu = -0.5
  near("a_S_", 2.0);
  near("a_S_max_", 2.2);
  near("hyperscaling", 3.0);                                  // 2 beta/nu + gamma/nu = 2 0.5 + 2.0
  EXPECT_EQ(testing::json_field(json, "runs_by_blocks"), 0);  // no point files: the table's means
  // the spreads: windows of rates (21 rates: up to two dropped on each side), and without L = 8
  EXPECT_GE(testing::json_field(json, "rate_c_windows"), 0);
  EXPECT_TRUE(std::isfinite(testing::json_field(json, "nu_without_smallest")));
  for (const char* text : {"beta/nu", "without L = 8", "2 beta/nu + gamma/nu", "errors from 3", "rates 1.91..2.09"})
    EXPECT_NE(out.out.find(text), std::string::npos) << text << "\n" << out.out;

  const auto bad = testing::sh("fss " + (dir / "summary.csv").string());
  EXPECT_EQ(bad.code, 2) << bad.out;
}

TEST(FssCommand, ResamplesBlocksOfThePointsSeriesWhereTheirFilesAreBesideTheTable) {
  const fs::path dir = testing::scratch_path("thicken-test-fss", "with-files");
  write_sweep(dir, true);
  const Fss blocks = run_fss(dir), table = run_fss(dir, " --from-table");
  ASSERT_EQ(blocks.run.code, 0) << blocks.run.out;
  ASSERT_EQ(table.run.code, 0) << table.run.out;
  EXPECT_EQ(testing::json_field(blocks.json, "runs_by_blocks"), 63) << blocks.run.out;
  EXPECT_EQ(testing::json_field(table.json, "runs_by_blocks"), 0);
  const double error = testing::json_field(blocks.json, "rate_c_error");
  EXPECT_NEAR(testing::json_field(blocks.json, "rate_c"), kRateC, 3 * error);
  EXPECT_NEAR(testing::json_field(blocks.json, "nu"), kNu, 3 * testing::json_field(blocks.json, "nu_error"));
  // both resample the same measurements: errors of one size (R's blocks of 1 are its binomial)
  EXPECT_NEAR(error, testing::json_field(table.json, "rate_c_error"), 0.5 * error);
}

}  // namespace
}  // namespace thicken
