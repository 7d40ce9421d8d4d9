// thicken analyze DUMP --stress-log LOG (apps/peer_eta.hpp) on a synthetic LAMMPS dump and log: the
// peer's eta_r series is sxz / (eta0 rate) row by row, its /summary mean and error are thicken run's
// estimator (analysis::estimate_mean) over strain > strain_min, the frames' contacts go beside it,
// and `thicken summary` reads them back as it reads a thicken run.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "analysis/mean_error.hpp"
#include "io/h5.hpp"
#include "io/lammps_dump.hpp"
#include "json_field.hpp"
#include "run_thicken.hpp"

namespace thicken {
namespace {

namespace fs = std::filesystem;

fs::path tmp(const std::string& name) { return testing::scratch_path("thicken-test-stress-log", name); }

TEST(StressLog, ThePeersEtaRIsWrittenWhereThickenRunKeepsItsOwn) {
  // 5^3 spheres 0.98 apart in a box of 4.9: every one touches its 6 neighbours (2E/N = 6). Frames at
  // steps 0, 100, 200, 300: strain 0, 2, 4, 6 at dt 0.01, rate 2.
  const fs::path dump = tmp("peer.dump"), log = tmp("peer.log"), out = tmp("peer.h5");
  {
    analysis::Snapshot s;
    s.L[0] = s.L[1] = s.L[2] = 4.9;
    for (int i = 0; i < 125; ++i)
      s.x.push_back(0.98 * (i % 5) + 0.1), s.y.push_back(0.98 * (i / 5 % 5) + 0.1),
          s.z.push_back(0.98 * (i / 25) + 0.1);
    io::DumpWriter w(dump.string());
    for (int step = 0; step <= 300; step += 100) w.write(s, step);
  }
  // sxz every 10 steps, correlated (a slow sine) plus a fast wiggle; Time = Step * dt as LAMMPS prints it.
  const double rate = 2, dt = 0.01, eta0 = 2.5, strain_min = 1;
  std::vector<double> late, eta;
  {
    std::ofstream o(log);
    o << "LAMMPS (29 Sep 2021 - Update 2)\nPer MPI rank memory allocation (min/avg/max) = 12.57 | 12.57 | 12.57 "
         "Mbytes\n"
      << "Step Time v_sxz \n";
    for (int step = 0; step <= 300; step += 10) {
      const double sxz = 400 + 50 * std::sin(step / 40.0) + ((step / 10) % 3) * 7.0;
      o << fmt::format("{:8d} {:12.8g} {:12.8g} \n", step, step * dt, sxz);
      if (step == 150) o << "WARNING: Pair brownian needs newton pair on for momentum conservation (x.cpp:459)\n";
      const double e = std::stod(fmt::format("{:.8g}", sxz)) / (eta0 * rate);
      eta.push_back(e);
      if (rate * step * dt > strain_min) late.push_back(e);
    }
    o << "Loop time of 1.25 on 1 procs for 300 steps with 125 atoms\n\nTotal wall time: 0:00:01\n";
  }
  fs::remove(out);
  const auto r = testing::sh(fmt::format("analyze {} --dt {} --rate {} --eta0 {} --strain-min {} --stress-log {} -o {}",
                                         dump.string(), dt, rate, eta0, strain_min, log.string(), out.string()));
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("eta_r"), std::string::npos) << r.out;

  const auto f = io::h5::File::open(out.string());
  const auto series = f.read<double>("timeseries/eta_r"), strain = f.read<double>("timeseries/strain");
  ASSERT_EQ(series.size(), eta.size());
  for (std::size_t i = 0; i < eta.size(); ++i) {
    EXPECT_DOUBLE_EQ(series[i], eta[i]) << "row " << i;
    EXPECT_DOUBLE_EQ(strain[i], rate * double(10 * i) * dt) << "row " << i;
  }
  const analysis::MeanEstimate expected = analysis::estimate_mean(late);
  const auto sum = f.open_group("summary");
  EXPECT_EQ(sum.attr_double("eta_r_mean"), expected.mean);
  EXPECT_EQ(sum.attr_double("eta_r_error"), expected.error);
  EXPECT_GT(expected.error, 0.0);
  EXPECT_EQ(sum.attr_int64("eta_r_samples"), static_cast<std::int64_t>(late.size()));
  EXPECT_EQ(sum.attr_double("eta_r_tau_int"), expected.tau_int);
  EXPECT_EQ(sum.attr_string("eta_r_method"), expected.method);
  EXPECT_EQ(sum.attr_double("strain_min"), strain_min);
  EXPECT_EQ(sum.attr_double("eta0"), eta0);
  // the frames' contacts per particle past strain 1: frames 2, 4, 6, each 6
  EXPECT_DOUBLE_EQ(sum.attr_double("mean_contacts_mean"), 6.0);
  EXPECT_EQ(sum.attr_int64("mean_contacts_samples"), 3);

  // One reader for both engines: thicken summary gives the same numbers.
  const auto s = testing::sh("summary --json " + out.string());
  ASSERT_EQ(s.code, 0) << s.out;
  using testing::json_field;
  EXPECT_EQ(json_field(s.out, "eta_r", "\"combined\""), expected.mean) << s.out;
  EXPECT_EQ(json_field(s.out, "eta_r_error", "\"combined\""), expected.error) << s.out;
  EXPECT_EQ(json_field(s.out, "mean_contacts", "\"combined\""), 6.0) << s.out;
  EXPECT_EQ(json_field(s.out, "runs", "\"combined\""), 1) << s.out;
  EXPECT_NE(s.out.find("\"R_4\":"), std::string::npos) << s.out;
}

}  // namespace
}  // namespace thicken
