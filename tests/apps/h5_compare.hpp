#pragma once
// Comparing two thicken output files dataset by dataset, bit for bit, for the restart tests.
#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

#include "engine/errors.hpp"
#include "io/h5.hpp"

namespace thicken::testing {

// /summary attributes that measure time, not results: left out of the comparisons.
inline const std::set<std::string> kTimingAttributes = {"wall_s", "particle_steps_per_s", "analysis_work_s",
                                                        "analysis_wait_s", "analysis_waits"};

// Every dataset path under `g` ("timeseries/eta_r", ...), depth first.
inline void dataset_paths(const io::h5::Group& g, const std::string& prefix, std::vector<std::string>& out) {
  for (const auto& name : g.children()) {
    const std::string path = prefix.empty() ? name : prefix + "/" + name;
    try {
      (void)g.open_dataset(name);
      out.push_back(path);
    } catch (const InputError&) {
      dataset_paths(g.open_group(name), path, out);
    }
  }
}

// The same datasets with the same values (as doubles, compared with ==), and the same /summary
// attributes except those named in `skip` (wall times and the like).
inline void expect_same_results(const std::string& a_path, const std::string& b_path,
                                const std::set<std::string>& skip) {
  const auto a = io::h5::File::open(a_path), b = io::h5::File::open(b_path);
  std::vector<std::string> da, db;
  for (const char* top : {"timeseries", "analysis", "particles", "spectrum"}) {
    if (a.exists(top)) dataset_paths(a.open_group(top), top, da);
    if (b.exists(top)) dataset_paths(b.open_group(top), top, db);
  }
  ASSERT_EQ(da, db);
  ASSERT_FALSE(da.empty());
  for (const auto& p : da) {
    const auto va = a.read<double>(p), vb = b.read<double>(p);
    ASSERT_EQ(va.size(), vb.size()) << p;
    for (std::size_t i = 0; i < va.size(); ++i) ASSERT_EQ(va[i], vb[i]) << p << "[" << i << "]";
  }
  const auto sa = a.open_group("summary"), sb = b.open_group("summary");
  ASSERT_EQ(sa.attr_names(), sb.attr_names());
  for (const auto& name : sa.attr_names()) {
    if (skip.count(name)) continue;
    try {
      EXPECT_EQ(sa.attr_double(name), sb.attr_double(name)) << "/summary " << name;
    } catch (const InputError&) {
      EXPECT_EQ(sa.attr_string(name), sb.attr_string(name)) << "/summary " << name;
    }
  }
}

}  // namespace thicken::testing
