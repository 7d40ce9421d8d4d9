// thicken summary --stress-log LOG (apps/peer_eta.hpp) on a synthetic LAMMPS log whose shear stress
// is an AR(1) series of known mean and correlation: the mean over the strain window is that mean, and
// the error is the analytic standard error of a correlated mean, which a naive error (one that took
// the rows as independent) misses by sqrt((1 + phi) / (1 - phi)) = 4.4 here.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "json_field.hpp"
#include "run_thicken.hpp"

namespace thicken {
namespace {

namespace fs = std::filesystem;

TEST(SummaryStressLog, MeanAndErrorOfAnAr1LogAreTheAnalyticOnes) {
  // Rows every 10 steps at dt 0.001, rate 2: strain 0.02 i at row i. Rows up to strain 1 and past
  // strain 801 hold values far off, which the window --strain-min 1.01 --strain-max 801.01 drops.
  const double rate = 2, eta0 = 2.5, dt = 0.001, mu = 400, phi = 0.9, sigma_e = 10;
  const int first = 51, last = 40050, rows = 40200;
  const fs::path log = testing::scratch_path("thicken-test-summary-log", "ar1.log");
  {
    std::mt19937_64 rng(33);
    std::normal_distribution<double> noise(0.0, 1.0);
    double x = mu + sigma_e / std::sqrt(1 - phi * phi) * noise(rng);  // stationary from the first row
    std::ofstream o(log);
    o << "LAMMPS (29 Sep 2021 - Update 2)\nStep Time v_sxz \n";
    for (int i = 0; i <= rows; ++i) {
      x = mu + phi * (x - mu) + sigma_e * noise(rng);
      const double sxz = i < first ? 1e6 : i > last ? -1e6 : x;
      o << fmt::format("{:8d} {:12.8g} {:12.8g} \n", 10 * i, 10 * i * dt, sxz);
    }
    o << "Loop time of 25.5 on 1 procs for " << 10 * rows << " steps with 1688 atoms\n";
  }
  const auto r =
      testing::sh(fmt::format("summary --stress-log {} --rate {} --eta0 {} --strain-min 1.01 "
                              "--strain-max 801.01 --json",
                              log.string(), rate, eta0));
  ASSERT_EQ(r.code, 0) << r.out;
  const double n = last - first + 1;
  // Var x = sigma_e^2 / (1 - phi^2) and 2 tau_int = (1 + phi) / (1 - phi): the error of the mean of
  // n rows is sigma_e / ((1 - phi) sqrt(n)), in eta_r units divided by eta0 rate.
  const double se = sigma_e / ((1 - phi) * std::sqrt(n)) / (eta0 * rate);
  const double mean = testing::json_field(r.out, "eta_r"), error = testing::json_field(r.out, "eta_r_error");
  EXPECT_NEAR(mean, mu / (eta0 * rate), 4 * se) << r.out;
  // The estimator's own error at n_eff = n / 19, about 2100: some 5 % (mean_error.hpp).
  EXPECT_NEAR(error, se, 0.2 * se) << r.out;
  EXPECT_EQ(testing::json_field(r.out, "strain_min"), 1.01) << r.out;
  EXPECT_EQ(testing::json_field(r.out, "strain_max"), 801.01) << r.out;
  EXPECT_EQ(testing::json_field(r.out, "runs", "\"combined\""), 1) << r.out;
  EXPECT_EQ(r.out.find("mean_contacts"), std::string::npos) << "a log has no contacts: " << r.out;

  // The text line names the log and gives the same figure.
  const auto text =
      testing::sh(fmt::format("summary --stress-log {} --rate {} --eta0 {} --strain-min 1.01 "
                              "--strain-max 801.01",
                              log.string(), rate, eta0));
  ASSERT_EQ(text.code, 0) << text.out;
  EXPECT_NE(
      text.out.find(log.string() + " (strain_min 1.01, strain_max 801.01):  eta_r " + fmt::format("{:.5g}", mean)),
      std::string::npos)
      << text.out;
}

}  // namespace
}  // namespace thicken
