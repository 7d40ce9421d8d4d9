// thicken sweep --merge (apps/sweep_merge.hpp): a sweep run in two folders, half its points in each,
// merged into one, gives the table of the whole sweep run in one folder (every column but the
// timings); merging again adds nothing; a point of other physics, a damaged output, the folder
// itself or no folder are refused with exit 2 and the folder left byte for byte as it was.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "tests/apps/run_thicken.hpp"

namespace thicken {
namespace {

namespace fs = std::filesystem;
using testing::sh;

fs::path tmp(const std::string& name) { return testing::scratch_path("thicken-test-sweep-merge", name); }

// The same two-point sweep into `folder`; `extra` adds [set] lines (other physics).
std::string sweep_file(const std::string& name, const fs::path& folder, const std::string& extra = "") {
  const fs::path p = tmp(name);
  fs::remove_all(folder);
  std::ofstream(p) << "scene = \"" << THICKEN_SOURCE_DIR << "/scenes/quick.toml\"\noutput = \"" << folder.string()
                   << "\"\njobs = 2\nthreads = 1\n[set]\nsystem.N = 300\nrun.strain = 0.2\nrun.strain_min = 0.05\n"
                   << "analysis.sample_every = 0.02\n"
                   << extra << "[grid]\nflow.rate = [1, 4]\n";
  return p.string();
}

std::string contents(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Each file's bytes; with_table false leaves out the table, which every merge writes anew.
std::map<std::string, std::string> folder_bytes(const fs::path& d, bool with_table = true) {
  std::map<std::string, std::string> m;
  for (const auto& e : fs::directory_iterator(d))
    if (with_table || e.path().filename().string().rfind("summary", 0) != 0)
      m[e.path().filename().string()] = contents(e.path());
  return m;
}

// The names of the files that differ (or are in only one), for a readable failure.
std::string changed(const std::map<std::string, std::string>& a, const std::map<std::string, std::string>& b) {
  std::string out;
  for (const auto& [name, bytes] : a)
    if (!b.count(name) || b.at(name) != bytes) out += " " + name;
  for (const auto& [name, _] : b)
    if (!a.count(name)) out += " " + name;
  return out;
}

// summary.csv as rows of cells, the timing columns (which differ between any two runs) left out.
std::vector<std::vector<std::string>> table_without_timings(const fs::path& csv) {
  std::ifstream in(csv);
  std::vector<std::vector<std::string>> rows;
  std::vector<bool> keep;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells, kept;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    if (keep.empty())
      for (const auto& c : cells) keep.push_back(c != "wall_s" && c != "particle_steps_per_s");
    for (std::size_t i = 0; i < cells.size() && i < keep.size(); ++i)
      if (keep[i]) kept.push_back(cells[i]);
    rows.push_back(kept);
  }
  return rows;
}

TEST(SweepMerge, TwoHalvesMergedEqualTheWholeSweep) {
  const fs::path whole = tmp("whole"), a = tmp("a"), b = tmp("b");
  const auto w = sh("sweep " + sweep_file("whole.toml", whole) + " --quiet");
  ASSERT_EQ(w.code, 0) << w.out;
  const std::string sa = sweep_file("a.toml", a), sb = sweep_file("b.toml", b);
  ASSERT_EQ(sh("sweep " + sa + " --point 0 --quiet").code, 0);
  ASSERT_EQ(sh("sweep " + sb + " --point 1 --quiet").code, 0);

  const auto m = sh("sweep " + sa + " --merge " + b.string());
  ASSERT_EQ(m.code, 0) << m.out;
  EXPECT_NE(m.out.find("merged 1 points"), std::string::npos) << m.out;
  EXPECT_NE(m.out.find("1 done here before, 0 done in neither"), std::string::npos) << m.out;
  EXPECT_TRUE(contents(a / "rate-4.h5") == contents(b / "rate-4.h5")) << "the merged output is not a copy";
  EXPECT_TRUE(fs::exists(a / "rate-4.done"));
  const auto merged = table_without_timings(a / "summary.csv");
  ASSERT_EQ(merged.size(), 3u);
  EXPECT_EQ(merged, table_without_timings(whole / "summary.csv"));

  const auto before = folder_bytes(a, false);
  const auto again = sh("sweep " + sa + " --merge " + b.string());
  ASSERT_EQ(again.code, 0) << again.out;
  EXPECT_NE(again.out.find("merged 0 points"), std::string::npos) << again.out;
  EXPECT_EQ(changed(before, folder_bytes(a, false)), "") << "a second merge changed the points";
}

TEST(SweepMerge, WhatCannotBeMergedIsRefusedAndTheFolderKept) {
  const fs::path a = tmp("keep-a"), other = tmp("other-physics"), damaged = tmp("damaged");
  const std::string sa = sweep_file("keep-a.toml", a);
  ASSERT_EQ(sh("sweep " + sa + " --point 0 --quiet").code, 0);
  const std::string so = sweep_file("other.toml", other, "lubrication.delta = 2e-3\n");
  ASSERT_EQ(sh("sweep " + so + " --point 1 --quiet").code, 0);
  const std::string sd = sweep_file("damaged.toml", damaged);  // a's physics, its output then cut in half
  ASSERT_EQ(sh("sweep " + sd + " --point 1 --quiet").code, 0);
  const fs::path h5 = damaged / "rate-4.h5";
  const auto a_before = folder_bytes(a);

  const auto phys = sh("sweep " + sa + " --merge " + other.string());
  EXPECT_EQ(phys.code, 2) << phys.out;
  EXPECT_NE(phys.out.find("lubrication.delta"), std::string::npos) << phys.out;
  EXPECT_NE(phys.out.find("rate-4.h5"), std::string::npos) << phys.out;

  const std::string bytes = contents(h5);
  std::ofstream(h5, std::ios::binary | std::ios::trunc) << bytes.substr(0, bytes.size() / 2);
  const auto cut = sh("sweep " + sa + " --merge " + damaged.string());
  EXPECT_EQ(cut.code, 2) << cut.out;
  EXPECT_NE(cut.out.find(h5.string()), std::string::npos) << cut.out;

  const auto self = sh("sweep " + sa + " --merge " + a.string());
  EXPECT_EQ(self.code, 2) << self.out;
  EXPECT_NE(self.out.find("own folder"), std::string::npos) << self.out;
  const auto none = sh("sweep " + sa + " --merge " + (a / "no-such-folder").string());
  EXPECT_EQ(none.code, 2) << none.out;
  EXPECT_NE(none.out.find("not a folder"), std::string::npos) << none.out;

  EXPECT_EQ(changed(a_before, folder_bytes(a)), "") << "a refused merge changed the folder";
}

}  // namespace
}  // namespace thicken
