#include "io/sweep_refine.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>

namespace thicken::io {

namespace {

using Values = std::vector<std::pair<std::string, double>>;

double value_of(const SweepPoint& p, const std::string& key) {
  for (const auto& [k, v] : p.values)
    if (k == key) return v;
  return std::nan("");  // not reached: refine.key is one of the varied keys (read_sweep)
}

// The points of each series, sorted by the refined key.
std::map<Values, std::vector<const SweepPoint*>> series_of(const std::vector<SweepPoint>& points,
                                                           const std::string& key) {
  std::map<Values, std::vector<const SweepPoint*>> series;
  for (const auto& p : points) {
    Values rest;
    for (const auto& kv : p.values)
      if (kv.first != key) rest.push_back(kv);
    series[rest].push_back(&p);
  }
  for (auto& [_, members] : series)
    std::sort(members.begin(), members.end(),
              [&](const SweepPoint* a, const SweepPoint* b) { return value_of(*a, key) < value_of(*b, key); });
  return series;
}

}  // namespace

double refine_middle(double a, double b) {
  const double exact = a > 0 && b > 0 ? std::sqrt(a * b) : 0.5 * (a + b);
  for (int digits = 3; digits <= 17; ++digits) {
    const double m = std::stod(fmt::format("{:.{}g}", exact, digits));
    if (a < m && m < b) return m;
  }
  return exact;
}

std::vector<SweepPoint> refined_points(const SweepSpec& spec, const std::vector<SweepPoint>& points,
                                       const RefineValue& by_of) {
  const SweepRefine& r = *spec.refine;
  std::set<std::string> names;
  for (const auto& p : points) names.insert(p.name);
  std::vector<SweepPoint> added;
  for (const auto& [_, members] : series_of(points, r.key)) {
    std::vector<std::pair<double, std::size_t>> jumps;  // |change|, interval; the largest first
    for (std::size_t i = 0; i + 1 < members.size(); ++i) {
      if (std::max(members[i]->depth, members[i + 1]->depth) + 1 > r.rounds) continue;
      const auto a = by_of(*members[i]), b = by_of(*members[i + 1]);
      if (a && b && std::abs(*a - *b) > r.threshold) jumps.emplace_back(std::abs(*a - *b), i);
    }
    std::stable_sort(jumps.begin(), jumps.end(), [](const auto& x, const auto& y) { return x.first > y.first; });
    if (r.per_round > 0 && jumps.size() > std::size_t(r.per_round)) jumps.resize(r.per_round);
    std::sort(jumps.begin(), jumps.end(), [](const auto& x, const auto& y) { return x.second < y.second; });
    for (const auto& [_, i] : jumps) {
      const SweepPoint &lo = *members[i], &hi = *members[i + 1];
      Values values = lo.values;
      for (auto& [k, v] : values)
        if (k == r.key) v = refine_middle(value_of(lo, r.key), value_of(hi, r.key));
      SweepPoint p = make_point(spec, values);
      p.depth = std::max(lo.depth, hi.depth) + 1;
      if (names.insert(p.name).second) added.push_back(std::move(p));
    }
  }
  return added;
}

RefineBound refine_bound(const SweepSpec& spec, const std::vector<SweepPoint>& listed,
                         const std::function<double(const SweepPoint&)>& cost) {
  RefineBound b;
  if (!spec.refine) return b;
  for (const auto& [_, members] : series_of(listed, spec.refine->key)) {
    if (members.size() < 2) continue;
    std::size_t n = (members.size() - 1) * ((std::size_t{1} << spec.refine->rounds) - 1);
    if (spec.refine->per_round > 0) n = std::min(n, std::size_t(spec.refine->per_round) * spec.refine->rounds);
    double mean = 0;
    for (const auto* p : members) mean += cost(*p) / double(members.size());
    b.points += n;
    b.cost += double(n) * mean;
  }
  return b;
}

}  // namespace thicken::io
