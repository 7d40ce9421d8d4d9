#include "io/sweep_combined.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "analysis/repeats.hpp"

namespace thicken::io {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool has(const Figures& f, const std::string& name) {
  return std::any_of(f.begin(), f.end(), [&](const auto& c) { return c.first == name; });
}
double at(const Figures& f, const std::string& name) {
  for (const auto& [c, v] : f)
    if (c == name) return v;
  return kNaN;
}
bool is_shared(const std::string& c) { return c == "N" || c == "L" || c == "dt"; }

}  // namespace

Figures combine_runs(const std::vector<const Figures*>& runs) {
  std::vector<std::string> columns;
  for (const Figures* r : runs)
    for (const auto& [c, _] : *r)
      if (std::find(columns.begin(), columns.end(), c) == columns.end()) columns.push_back(c);
  auto in_any = [&](const std::string& c) { return std::find(columns.begin(), columns.end(), c) != columns.end(); };
  Figures out;
  for (const auto& c : columns) {
    if (in_any(c + "_error")) {
      std::vector<double> v, e;
      for (const Figures* r : runs)
        if (has(*r, c)) v.push_back(at(*r, c)), e.push_back(at(*r, c + "_error"));
      const auto combined = analysis::combine_repeats(v, e);
      out.emplace_back(c, combined.mean);
      out.emplace_back(c + "_error", combined.error);
    } else if (is_shared(c)) {
      double common = at(*runs.front(), c);
      for (const Figures* r : runs)
        if (!(at(*r, c) == common)) common = kNaN;  // differ, or missing in one
      out.emplace_back(c, common);
    }
  }
  return out;
}

std::vector<CombinedRow> combine_seeds(const std::vector<SweepRow>& rows) {
  std::vector<CombinedRow> out;
  std::vector<std::vector<const Figures*>> members;
  for (const auto& r : rows) {
    Figures key;
    for (const auto& kv : r.values)
      if (kv.first != kSeedKey) key.push_back(kv);
    auto it = std::find_if(out.begin(), out.end(), [&](const CombinedRow& c) { return c.values == key; });
    if (it == out.end()) {
      out.push_back({{}, key, 0, {}});
      members.emplace_back();
      it = out.end() - 1;
    }
    it->points.push_back(r.name);
    if (r.status == "ok") members[std::size_t(it - out.begin())].push_back(&r.figures), ++it->seeds;
  }
  for (std::size_t i = 0; i < out.size(); ++i)
    if (!members[i].empty()) out[i].figures = combine_runs(members[i]);
  return out;
}

}  // namespace thicken::io
