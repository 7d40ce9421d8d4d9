// thicken sweep (apps/sweep_command.cpp, io/sweep_file.hpp): a 4-point sweep killed at several
// moments and resumed ends with the same point files, bit for bit, and the same table as one that
// ran straight through; finished points are skipped, a failed point is reported and not retried
// unless asked, a physics change is refused naming the key, bad sweep files name file and key; the
// seeds of a point combined into one row.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "analysis/repeats.hpp"
#include "io/h5.hpp"
#include "tests/apps/h5_compare.hpp"
#include "tests/apps/json_field.hpp"
#include "tests/apps/run_thicken.hpp"
#include "tests/apps/sweep_table.hpp"

namespace thicken {
namespace {

namespace fs = std::filesystem;
using testing::sh;

fs::path tmp(const std::string& name) { return testing::scratch_path("thicken-test-sweep", name); }

// A sweep file writing into `folder`, with `extra` appended (more [set] keys).
std::string sweep_file(const std::string& name, const std::string& folder, const std::string& grid,
                       const std::string& extra_set = "", double strain = 0.6) {
  const fs::path p = tmp(name);
  std::ofstream(p) << "scene = \"" << THICKEN_SOURCE_DIR << "/scenes/quick.toml\"\noutput = \"" << folder
                   << "\"\njobs = 2\nthreads = 1\ncheckpoint_every = 0.03\n[set]\nsystem.N = 300\nrun.strain = "
                   << strain << "\n"
                   << "run.strain_min = 0.1\nanalysis.sample_every = 0.02\n"
                   << extra_set << "[grid]\n"
                   << grid;
  return p.string();
}

const char* kGrid = "flow.rate = [1, 5]\nsystem.seed = [1, 2]\n";
bool same(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }
const char* kPoints[] = {"rate-1_seed-1", "rate-1_seed-2", "rate-5_seed-1", "rate-5_seed-2"};
using testing::table_without_timings;

TEST(Sweep, KilledAndResumedEqualsAnUninterruptedSweep) {
  const fs::path a = tmp("straight"), b = tmp("killed");
  fs::remove_all(a), fs::remove_all(b);
  // With trajectories: their frames continue across the kills too, and Fig. 5 draws one.
  const char* traj = "output.trajectory_every = 0.2\n";
  const std::string sa = sweep_file("straight.toml", a.string(), kGrid, traj),
                    sb = sweep_file("killed.toml", b.string(), kGrid, traj);
  const auto r = sh("sweep " + sa + " --quiet");
  ASSERT_EQ(r.code, 0) << r.out;
  int kills = 0, code = -1;
  for (const double t : {0.5, 1.0, 1.5, 2.0, 3.0, 4.0, 6.0, 600.0}) {
    code = testing::run_killed_after(t, "sweep " + sb + " --quiet");
    if (code == 0) break;
    ASSERT_EQ(code, 137) << "attempt after " << t << " s";
    ++kills;
  }
  ASSERT_EQ(code, 0);
  ASSERT_GE(kills, 2) << "the sweep was too fast to be killed midway";
  for (const char* p : kPoints)
    testing::expect_same_results((a / (std::string(p) + ".h5")).string(), (b / (std::string(p) + ".h5")).string(),
                                 testing::kTimingAttributes);
  EXPECT_EQ(table_without_timings(a / "summary.csv"), table_without_timings(b / "summary.csv"));

  // Done is done: a rerun starts nothing and leaves the files as they are.
  const auto before = fs::last_write_time(a / "rate-5_seed-2.h5");
  const auto again = sh("sweep " + sa);
  EXPECT_EQ(again.code, 0) << again.out;
  EXPECT_NE(again.out.find("4 done, 0 failed before, 0 to run"), std::string::npos) << again.out;
  EXPECT_EQ(fs::last_write_time(a / "rate-5_seed-2.h5"), before);

  // A changed physics key is refused, naming it; nothing runs.
  const std::string changed = sweep_file("changed.toml", a.string(), kGrid, std::string(traj) + "contact.mu = 0.5\n");
  const auto refused = sh("sweep " + changed);
  EXPECT_EQ(refused.code, 2) << refused.out;
  EXPECT_NE(refused.out.find("contact.mu"), std::string::npos) << refused.out;

  // The figures of the sweep: every PNG written, and a PNG it is.
  const auto plot = sh("plot " + a.string());
  ASSERT_EQ(plot.code, 0) << plot.out;
  for (const char* fig : {"fig1a_flow_curve", "fig1b_stress_strain", "fig2_rk_strain", "fig3_R", "fig4_P_S_Smax",
                          "figS1_eta_sigma", "figS2_eta_X", "fig_contact_energy", "spectrum", "fig5_network"}) {
    std::ifstream png(a / "figures" / (std::string(fig) + ".png"), std::ios::binary);
    char magic[8] = {};
    png.read(magic, 8);
    EXPECT_EQ(std::string(magic + 1, 3), "PNG") << fig;
  }
  EXPECT_TRUE(fs::exists(a / "figures" / "fig5_frame.bonds.dump"));  // Fig. 5's frame, for OVITO too
  // -o OUTDIR after the folder reaches the script with its value.
  const auto elsewhere = sh("plot " + a.string() + " -o " + (a / "elsewhere").string());
  ASSERT_EQ(elsewhere.code, 0) << elsewhere.out;
  EXPECT_TRUE(fs::exists(a / "elsewhere" / "figS2_eta_X.png")) << elsewhere.out;

  const auto status = sh("sweep " + sa + " --status");
  EXPECT_EQ(status.code, 0);
  EXPECT_NE(status.out.find("4 done, 0 running, 0 interrupted, 0 failed, 0 not run"), std::string::npos) << status.out;
}

// thicken plot on a sweep one of whose point files was cut short (issue 32): it printed a Python
// traceback; now it names the point, leaves it out and draws the rest. The table (--summary) does
// the same: the point's row says "unreadable".
TEST(Sweep, AnUnreadablePointIsNamedAndTheRestIsPlottedAndTabulated) {
  const fs::path d = tmp("plot-truncated");
  fs::remove_all(d);
  ASSERT_EQ(
      sh("sweep " + sweep_file("plot-truncated.toml", d.string(), "flow.rate = [1, 5]\n", "", 0.15) + " --quiet").code,
      0);
  fs::resize_file(d / "rate-5.h5", fs::file_size(d / "rate-5.h5") / 2);
  const auto plot = sh("plot " + d.string());
  EXPECT_EQ(plot.code, 0) << plot.out;
  EXPECT_NE(plot.out.find("point rate-5: cannot be read, left out of every figure"), std::string::npos) << plot.out;
  EXPECT_EQ(plot.out.find("Traceback"), std::string::npos) << plot.out;
  std::ifstream png(d / "figures" / "fig1a_flow_curve.png", std::ios::binary);
  char magic[8] = {};
  png.read(magic, 8);
  EXPECT_EQ(std::string(magic + 1, 3), "PNG");
  // The table of the others is still written; the damaged point's row says so.
  const auto table = sh("sweep " + (tmp("plot-truncated.toml")).string() + " --summary");
  EXPECT_EQ(table.code, 0) << table.out;
  EXPECT_NE(table.out.find("point rate-5 is done but its output cannot be read"), std::string::npos) << table.out;
  std::ifstream csv(d / "summary.csv");
  const std::string rows((std::istreambuf_iterator<char>(csv)), {});
  EXPECT_NE(rows.find("rate-5,5,unreadable"), std::string::npos) << rows;
  EXPECT_NE(rows.find("rate-1,1,ok"), std::string::npos) << rows;
}

// The seeds of a point as one row (/combined of summary.h5, summary-combined.csv), by the one rule of
// analysis/repeats.hpp; `thicken summary` of the two seeds' files gives the same numbers.
TEST(Sweep, TheCombinedTableAndThickenSummaryCombineTheSeedsByOneRule) {
  const fs::path d = tmp("combined");
  fs::remove_all(d);
  ASSERT_EQ(sh("sweep " + sweep_file("combined.toml", d.string(), kGrid, "", 0.3) + " --quiet").code, 0);
  const auto f = io::h5::File::open((d / "summary.h5").string());
  const auto points = f.open_group("points"), combined = f.open_group("combined");
  EXPECT_EQ(combined.attr_string("grid_keys"), "flow.rate");
  EXPECT_EQ(combined.attr_string("points"), "rate-1_seed-1 rate-1_seed-2\nrate-5_seed-1 rate-5_seed-2");
  EXPECT_EQ(combined.read<double>("flow.rate"), (std::vector<double>{1, 5}));
  EXPECT_EQ(combined.read<std::int64_t>("seeds"), (std::vector<std::int64_t>{2, 2}));
  EXPECT_FALSE(combined.exists("system.seed"));
  EXPECT_FALSE(combined.exists("wall_s"));  // one run's bookkeeping stays in /points
  EXPECT_EQ(combined.read<double>("N"), (std::vector<double>{300, 300}));
  int checked = 0;
  for (const auto& c : points.children()) {
    if (!points.exists(c + "_error")) continue;
    const auto v = points.read<double>(c), e = points.read<double>(c + "_error");  // rows: rate 1 seeds 1, 2; rate 5
    const auto cv = combined.read<double>(c), ce = combined.read<double>(c + "_error");
    for (std::size_t row = 0; row < 2; ++row) {
      const std::vector<double> vs = {v[2 * row], v[2 * row + 1]}, es = {e[2 * row], e[2 * row + 1]};
      const analysis::Estimate want = analysis::combine_repeats(vs, es);
      EXPECT_TRUE(same(cv[row], want.mean)) << c << " row " << row << ": " << cv[row] << " " << want.mean;
      EXPECT_TRUE(same(ce[row], want.error)) << c << " row " << row << ": " << ce[row] << " " << want.error;
    }
    ++checked;
  }
  EXPECT_GE(checked, 10) << "eta_r, sigma_xz, N1, N2, mean_contacts, R_k, P_k, ...";
  std::ifstream csv(d / "summary-combined.csv");
  std::string header, row1, row2, more;
  std::getline(csv, header), std::getline(csv, row1), std::getline(csv, row2);
  EXPECT_EQ(header.rfind("points,flow.rate,seeds,eta_r,eta_r_error,", 0), 0u) << header;
  EXPECT_EQ(row1.rfind("rate-1_seed-1 rate-1_seed-2,1,2,", 0), 0u) << row1;
  EXPECT_EQ(row2.rfind("rate-5_seed-1 rate-5_seed-2,5,2,", 0), 0u) << row2;
  EXPECT_FALSE(std::getline(csv, more));

  // thicken summary of the two files of rate 5: the same combination as the table's row.
  const auto s = sh("summary --json " + (d / "rate-5_seed-1.h5").string() + " " + (d / "rate-5_seed-2.h5").string());
  ASSERT_EQ(s.code, 0) << s.out;
  for (const std::string q : {"eta_r", "eta_r_error", "mean_contacts", "mean_contacts_error", "R_4", "R_4_error"})
    EXPECT_TRUE(same(testing::json_field(s.out, q, "\"combined\""), combined.read<double>(q)[1])) << q << "\n" << s.out;
  EXPECT_NE(s.out.find("\"runs\":2"), std::string::npos) << s.out;
  // Without --json, one line per run and the combination.
  const auto text = sh("summary " + (d / "rate-5_seed-1.h5").string() + " " + (d / "rate-5_seed-2.h5").string());
  EXPECT_EQ(text.code, 0) << text.out;
  EXPECT_NE(text.out.find("combined, 2 runs"), std::string::npos) << text.out;
  // Two rates are not one point.
  const auto two = sh("summary " + (d / "rate-1_seed-1.h5").string() + " " + (d / "rate-5_seed-1.h5").string());
  EXPECT_EQ(two.code, 2) << two.out;
  EXPECT_NE(two.out.find("flow.rate"), std::string::npos) << two.out;
}

TEST(Sweep, AFailedPointIsReportedAndNotRetriedUnlessAsked) {
  const fs::path d = tmp("failing");
  fs::remove_all(d);
  // dt = 0.002 blows up at once (exit 3); 1e-5 runs
  const std::string s = sweep_file("failing.toml", d.string(), "integrator.dt = [1e-5, 0.002]\n", "", 0.05);
  const auto first = sh("sweep " + s);
  EXPECT_EQ(first.code, 3) << first.out;
  EXPECT_NE(first.out.find("dt-0.002 failed (exit 3)"), std::string::npos) << first.out;
  EXPECT_TRUE(fs::exists(d / "dt-1e-05.done"));
  const auto second = sh("sweep " + s);
  EXPECT_EQ(second.code, 3);
  EXPECT_NE(second.out.find("failed before, not retried"), std::string::npos) << second.out;
  EXPECT_NE(second.out.find("0 to run"), std::string::npos) << second.out;
  const auto retried = sh("sweep " + s + " --retry-failed");
  EXPECT_EQ(retried.code, 3);
  EXPECT_NE(retried.out.find("1 to run"), std::string::npos) << retried.out;
  std::ifstream csv(d / "summary.csv");
  std::string all((std::istreambuf_iterator<char>(csv)), {});
  EXPECT_NE(all.find("dt-0.002,0.002,failed"), std::string::npos) << all;
}

TEST(Sweep, BadSweepFilesNameTheFileAndTheKey) {
  const fs::path d = tmp("bad");
  const auto unknown = sh("sweep " + sweep_file("bad1.toml", d.string(), "flow.rate = [1]\n", "contact.mu_s = 1\n"));
  EXPECT_EQ(unknown.code, 2);
  EXPECT_NE(unknown.out.find("contact.mu_s"), std::string::npos) << unknown.out;
  EXPECT_NE(unknown.out.find("bad1.toml"), std::string::npos) << unknown.out;
  const auto words = sh("sweep " + sweep_file("bad2.toml", d.string(), "flow.rate = [\"fast\"]\n"));
  EXPECT_EQ(words.code, 2);
  EXPECT_NE(words.out.find("grid.flow.rate"), std::string::npos) << words.out;
  const auto range = sh("sweep " + sweep_file("bad3.toml", d.string(), "flow.rate = [1, -2]\n"));
  EXPECT_EQ(range.code, 2);
  EXPECT_NE(range.out.find("flow.rate"), std::string::npos) << range.out;
  EXPECT_NE(range.out.find("rate--2"), std::string::npos) << range.out;
  const auto missing = sh("sweep " + tmp("none.toml").string());
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.out.find("sweep file not found"), std::string::npos) << missing.out;
  EXPECT_FALSE(fs::exists(d / "summary.csv"));
}

TEST(Sweep, DryRunListsThePointsAndTheirCost) {
  const fs::path d = tmp("dry");
  fs::remove_all(d);
  const auto r = sh("sweep " + sweep_file("dry.toml", d.string(), kGrid) + " --dry-run");
  ASSERT_EQ(r.code, 0) << r.out;
  for (const char* p : kPoints) EXPECT_NE(r.out.find(p), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("expected wall time"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(d / "rate-1_seed-1.h5"));  // nothing ran
}

}  // namespace
}  // namespace thicken
