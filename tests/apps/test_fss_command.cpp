// thicken fss on a sweep table with a known answer: rows drawn from chosen scaling functions
// (R: critical rate 2, nu 0.8; P ~ L^-0.5, S ~ L^1.7, S_max ~ L^2.2 about it), 2 % noise, written
// by the sweep's own table writer; the command must give them back within 3 of its errors.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <regex>

#include "io/sweep_summary.hpp"
#include "run_thicken.hpp"

namespace thicken {
namespace {

namespace fs = std::filesystem;

double json_number(const std::string& json, const std::string& key) {
  const std::regex re("\"" + key + "\": ([-0-9.eE+]+)");
  std::smatch m;
  if (!std::regex_search(json, m, re)) ADD_FAILURE() << key << " not in " << json;
  return m.size() > 1 ? std::stod(m[1]) : NAN;
}

TEST(FssCommand, RecoversTheExponentsOfASyntheticSweep) {
  const fs::path dir = testing::scratch_path("thicken-test-fss", "sweep");
  fs::create_directories(dir);
  std::mt19937_64 rng(5);
  std::normal_distribution<double> g;
  std::vector<io::SweepRow> rows;
  for (const double L : {8.0, 16.0, 32.0}) {
    for (int i = 0; i <= 20; ++i) {
      const double rate = 1.9 + 0.2 * i / 20.0, x = (rate - 2.0) * std::pow(L, 1 / 0.8);
      const double bump = 1.0 / (1.0 + x * x);
      io::SweepRow r;
      r.name = "point";
      r.status = "ok";
      r.values = {{"flow.rate", rate}};
      auto put = [&](const std::string& name, double v, double e) {
        r.figures.emplace_back(name, v + e * g(rng));
        r.figures.emplace_back(name + "_error", e);
      };
      put("R_4", 0.5 * (1 + std::tanh(x)), 0.01);
      const double P = std::pow(L, -0.5) * (1 + std::tanh(x)), S = std::pow(L, 1.7) * bump;
      const double M = std::pow(L, 2.2) * bump;
      put("P_4", P, 0.02 * P + 1e-4), put("S_4", S, 0.02 * S), put("S_max_4", M, 0.02 * M);
      r.figures.emplace_back("L", L);
      rows.push_back(r);
    }
  }
  io::write_sweep_table(rows, (dir / "summary.csv").string(), (dir / "summary.h5").string());
  const auto out = testing::sh("fss " + (dir / "summary.h5").string() + " --bootstrap 30");
  ASSERT_EQ(out.code, 0) << out.out;
  std::ifstream in(dir / "fss-k4.json");
  const std::string json((std::istreambuf_iterator<char>(in)), {});
  const auto near = [&](const std::string& key, double truth) {
    const double v = json_number(json, key), e = json_number(json, key + "_error");
    EXPECT_GT(e, 0) << key;
    EXPECT_NEAR(v, truth, 3 * e) << key << "\n" << out.out;
  };
  near("rate_c", 2.0);
  near("nu", 0.8);
  near("a_P_", 0.5 * -1.0);  // y = L^(-a) P collapses at a = -beta/nu = -0.5
  near("a_S_", 1.7);
  near("a_S_max_", 2.2);
  EXPECT_NE(out.out.find("beta/nu"), std::string::npos) << out.out;
  EXPECT_NE(out.out.find("without L = 8"), std::string::npos) << out.out;

  const auto bad = testing::sh("fss " + (dir / "summary.csv").string());
  EXPECT_EQ(bad.code, 2) << bad.out;
}

}  // namespace
}  // namespace thicken
