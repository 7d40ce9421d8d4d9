#include "io/sweep_summary.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>

#include "engine/errors.hpp"
#include "io/h5.hpp"
#include "io/replace_file.hpp"
#include "io/snapshot_n_eff.hpp"
#include "io/sweep_combined.hpp"

namespace thicken::io {

namespace {

void figure(Figures& r, const h5::Group& g, const std::string& attr, const std::string& column) {
  r.emplace_back(column, g.has_attr(attr) ? g.attr_double(attr) : std::nan(""));
}

// sd / |mean| of sigma_xz over the samples past strain_min: how strongly the stress fluctuates.
double relative_fluctuation(const h5::File& f, double strain_min) {
  const auto strain = f.read<double>("timeseries/strain");
  const auto stress = f.read<double>("timeseries/stress");
  double s1 = 0, s2 = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < strain.size() && 6 * i + 4 < stress.size(); ++i) {
    if (!(strain[i] > strain_min)) continue;
    const double v = stress[6 * i + 4];
    s1 += v, s2 += v * v, ++n;
  }
  if (n < 2) return std::nan("");
  const double mean = s1 / double(n), var = (s2 - s1 * mean) / double(n - 1);
  return mean != 0 ? std::sqrt(std::max(var, 0.0)) / std::abs(mean) : std::nan("");
}

// A number stored as text (scene_flat), NaN when it is none (a damaged file).
double number(const std::string& text) {
  double v = std::nan("");
  const auto [end, err] = std::from_chars(text.data(), text.data() + text.size(), v);
  return err == std::errc() && end == text.data() + text.size() ? v : std::nan("");
}

}  // namespace

Figures read_run_figures(const h5::File& f) {
  Figures r;
  if (!f.exists("summary")) return {};
  const auto s = f.open_group("summary");
  for (const char* name : {"eta_r", "eta_r_total", "sigma_xz", "mean_contacts", "N1", "N2"}) {
    figure(r, s, std::string(name) + "_mean", name);
    figure(r, s, std::string(name) + "_error", std::string(name) + "_error");
  }
  figure(r, s, "eta_r_n_eff", "eta_r_n_eff");
  figure(r, s, "eta_r_converged", "eta_r_converged");
  // an analyze output has no stress series
  r.emplace_back("sigma_xz_rel_fluctuation",
                 f.exists("timeseries/stress")
                     ? relative_fluctuation(f, s.has_attr("strain_min") ? s.attr_double("strain_min") : 0.0)
                     : std::nan(""));
  figure(r, s, "max_overlap", "max_overlap");  // the run's largest, in d: the paper keeps it under 3 %
  if (f.exists("analysis")) {
    const auto an = f.open_group("analysis");
    for (const auto& g : an.children()) {
      if (g.size() < 2 || g[0] != 'k' || !std::isdigit(static_cast<unsigned char>(g[1]))) continue;  // k<K> only
      const auto kg = an.open_group(g);
      for (const char* q : {"R", "P", "S", "S_max"}) {
        figure(r, kg, std::string(q) + "_mean", fmt::format("{}_{}", q, g.substr(1)));
        figure(r, kg, std::string(q) + "_error", fmt::format("{}_{}_error", q, g.substr(1)));
        // R_k's independent snapshots: its binomial error in thicken fss (an older output's from
        // its series)
        if (q == std::string("R"))
          r.emplace_back(fmt::format("R_{}_n_eff", g.substr(1)),
                         kg.has_attr("R_n_eff") ? kg.attr_double("R_n_eff") : snapshots_n_eff(f, "analysis/" + g));
      }
    }
  }
  figure(r, s, "strain_simulated", "strain_simulated");
  figure(r, s, "wall_s", "wall_s");
  figure(r, s, "particle_steps_per_s", "particle_steps_per_s");
  figure(r, s, "N", "N");
  // the box edge, for finite-size scaling (scene_flat stores every key as text)
  const auto params = f.open_group("parameters");
  r.emplace_back("L", params.has_attr("system.L") ? number(params.attr_string("system.L")) : std::nan(""));
  figure(r, s, "dt", "dt");
  return r;
}

SweepRow read_point_row(const SweepPoint& p, const std::string& output, const std::string& status) {
  SweepRow r;
  r.name = p.name;
  r.status = status;
  r.values = p.values;
  if (output.empty()) return r;               // a point without results
  const h5::File f = h5::File::open(output);  // InputError when it is missing or damaged
  if (!f.exists("summary")) return r;
  // A row carries its own point's results only: the file's scene has the point's values.
  const auto params = f.open_group("parameters");
  for (const auto& [key, v] : p.values) {
    const std::string text = params.has_attr(key) ? params.attr_string(key) : std::string("(none)");
    if (!(number(text) == v))
      throw InputError(fmt::format("{}: /parameters {}: {}, but point {} has {}: the output of another point", output,
                                   key, text, p.name, v));
  }
  r.figures = read_run_figures(f);
  const auto s = f.open_group("summary");
  if (s.has_attr("stopped_on")) r.stopped_on = s.attr_string("stopped_on");
  if (s.has_attr("status") && s.attr_string("status") != "completed") r.status = "failed";
  return r;
}

namespace {

// Column names in first-appearance order over the rows.
template <class Row, class Get>
std::vector<std::string> union_of(const std::vector<Row>& rows, Get get) {
  std::vector<std::string> names;
  for (const auto& r : rows)
    for (const auto& [c, _] : get(r))
      if (std::find(names.begin(), names.end(), c) == names.end()) names.push_back(c);
  return names;
}

double value(const Figures& v, const std::string& k) {
  for (const auto& [name, x] : v)
    if (name == k) return x;
  return std::numeric_limits<double>::quiet_NaN();
}

std::string cell(double x) { return std::isnan(x) ? std::string() : fmt::format("{:.17g}", x); }

std::string joined(const std::vector<std::string>& parts, const char* sep) {
  return fmt::format("{}", fmt::join(parts, sep));
}

// Whole or not at all: a temporary file renamed over the table.
void write_csv(const std::string& path, const std::vector<std::vector<std::string>>& lines) {
  const std::string tmp = path + ".tmp";
  std::ofstream out(tmp);
  for (const auto& l : lines) out << joined(l, ",") << "\n";
  out.close();
  if (const auto ec = replace_file(tmp, path))
    throw IoError(fmt::format("{}: cannot write the table: {}", path, ec.message()));
}

// One dataset per name, at(row, name) for each of the rows.
void write_columns(h5::Group& g, const std::vector<std::string>& names,
                   const std::function<double(std::size_t, const std::string&)>& at, std::size_t rows) {
  for (const auto& c : names) {
    std::vector<double> col;
    for (std::size_t i = 0; i < rows; ++i) col.push_back(at(i, c));
    g.create_dataset<double>(c).append(col);
  }
}

}  // namespace

void write_sweep_table(const std::vector<SweepRow>& rows, const std::string& csv, const std::string& h5,
                       const std::string& combined_csv) {
  const auto keys = union_of(rows, [](const SweepRow& r) -> const Figures& { return r.values; });
  const auto columns = union_of(rows, [](const SweepRow& r) -> const Figures& { return r.figures; });
  const auto combined = combine_seeds(rows);
  const auto ckeys = union_of(combined, [](const CombinedRow& r) -> const Figures& { return r.values; });
  const auto ccolumns = union_of(combined, [](const CombinedRow& r) -> const Figures& { return r.figures; });
  {
    std::vector<std::vector<std::string>> lines{{"point"}};
    lines[0].insert(lines[0].end(), keys.begin(), keys.end());
    lines[0].insert(lines[0].end(), {"status", "stopped_on"});
    lines[0].insert(lines[0].end(), columns.begin(), columns.end());
    for (const auto& r : rows) {
      auto& l = lines.emplace_back(std::vector<std::string>{r.name});
      for (const auto& k : keys) l.push_back(fmt::format("{:.17g}", value(r.values, k)));
      l.insert(l.end(), {r.status, r.stopped_on});
      for (const auto& c : columns) l.push_back(cell(value(r.figures, c)));
    }
    write_csv(csv, lines);
  }
  if (!combined_csv.empty()) {
    std::vector<std::vector<std::string>> lines{{"points"}};
    lines[0].insert(lines[0].end(), ckeys.begin(), ckeys.end());
    lines[0].push_back("seeds");
    lines[0].insert(lines[0].end(), ccolumns.begin(), ccolumns.end());
    for (const auto& r : combined) {
      auto& l = lines.emplace_back(std::vector<std::string>{joined(r.points, " ")});
      for (const auto& k : ckeys) l.push_back(fmt::format("{:.17g}", value(r.values, k)));
      l.push_back(std::to_string(r.seeds));
      for (const auto& c : ccolumns) l.push_back(cell(value(r.figures, c)));
    }
    write_csv(combined_csv, lines);
  }
  const std::string tmp = h5 + ".tmp";
  {
    h5::File f = h5::File::create(tmp);
    auto g = f.group("points");
    std::vector<std::string> names, statuses, stops;
    for (const auto& r : rows) {
      names.push_back(r.name), statuses.push_back(r.status);
      stops.push_back(r.stopped_on.empty() ? std::string("-") : r.stopped_on);
    }
    g.set_attr("name", joined(names, "\n"));
    g.set_attr("status", joined(statuses, "\n"));
    g.set_attr("stopped_on", joined(stops, "\n"));
    g.set_attr("rows", static_cast<std::int64_t>(rows.size()));
    g.set_attr("grid_keys", joined(keys, " "));
    write_columns(
        g, keys, [&](std::size_t i, const std::string& k) { return value(rows[i].values, k); }, rows.size());
    write_columns(
        g, columns, [&](std::size_t i, const std::string& c) { return value(rows[i].figures, c); }, rows.size());
    auto c = f.group("combined");
    std::vector<std::string> points;
    std::vector<std::int64_t> seeds;
    for (const auto& r : combined) points.push_back(joined(r.points, " ")), seeds.push_back(r.seeds);
    c.set_attr("points", joined(points, "\n"));
    c.set_attr("rows", static_cast<std::int64_t>(combined.size()));
    c.set_attr("grid_keys", joined(ckeys, " "));
    c.set_attr("seed_key", kSeedKey);
    c.set_attr("definition",
               "points that differ only in the seed key as one row: each figure with an _error "
               "combined by analysis/repeats.hpp (weighted mean, error at least the seeds' spread)");
    write_columns(
        c, ckeys, [&](std::size_t i, const std::string& k) { return value(combined[i].values, k); }, combined.size());
    c.create_dataset<std::int64_t>("seeds").append(seeds);
    write_columns(
        c, ccolumns, [&](std::size_t i, const std::string& k) { return value(combined[i].figures, k); },
        combined.size());
    f.close();
  }
  if (const auto ec = replace_file(tmp, h5))
    throw IoError(fmt::format("{}: cannot write the table: {}", h5, ec.message()));
}

}  // namespace thicken::io
