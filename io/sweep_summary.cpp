#include "io/sweep_summary.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include "engine/errors.hpp"
#include "io/h5.hpp"
#include "io/replace_file.hpp"

namespace thicken::io {

namespace {

void figure(SweepRow& r, const h5::Group& g, const std::string& attr, const std::string& column) {
  r.figures.emplace_back(column, g.has_attr(attr) ? g.attr_double(attr) : std::nan(""));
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

SweepRow read_point_row(const SweepPoint& p, const std::string& output, const std::string& status) {
  SweepRow r;
  r.name = p.name;
  r.status = status;
  r.values = p.values;
  if (output.empty()) return r;  // a point without results
  const h5::File f = h5::File::open(output);  // InputError when it is missing or damaged
  if (!f.exists("summary")) return r;
  const auto s = f.open_group("summary");
  for (const char* name : {"eta_r", "eta_r_total", "sigma_xz", "mean_contacts", "N1", "N2"}) {
    figure(r, s, std::string(name) + "_mean", name);
    figure(r, s, std::string(name) + "_error", std::string(name) + "_error");
  }
  figure(r, s, "eta_r_n_eff", "eta_r_n_eff");
  figure(r, s, "eta_r_converged", "eta_r_converged");
  r.figures.emplace_back("sigma_xz_rel_fluctuation",
                         relative_fluctuation(f, s.has_attr("strain_min") ? s.attr_double("strain_min") : 0.0));
  figure(r, s, "max_overlap", "max_overlap");  // the run's largest, in d: the paper keeps it under 3 %
  if (f.exists("analysis")) {
    const auto an = f.open_group("analysis");
    for (const auto& g : an.children()) {
      if (g.size() < 2 || g[0] != 'k' || !std::isdigit(static_cast<unsigned char>(g[1]))) continue;  // k<K> only
      const auto kg = an.open_group(g);
      for (const char* q : {"R", "P", "S", "S_max"}) {
        figure(r, kg, std::string(q) + "_mean", fmt::format("{}_{}", q, g.substr(1)));
        figure(r, kg, std::string(q) + "_error", fmt::format("{}_{}_error", q, g.substr(1)));
      }
    }
  }
  figure(r, s, "strain_simulated", "strain_simulated");
  figure(r, s, "wall_s", "wall_s");
  figure(r, s, "particle_steps_per_s", "particle_steps_per_s");
  figure(r, s, "N", "N");
  // the box edge, for finite-size scaling (scene_flat stores every key as text)
  const auto params = f.open_group("parameters");
  r.figures.emplace_back("L", params.has_attr("system.L") ? number(params.attr_string("system.L")) : std::nan(""));
  figure(r, s, "dt", "dt");
  if (s.has_attr("stopped_on")) r.stopped_on = s.attr_string("stopped_on");
  if (s.has_attr("status") && s.attr_string("status") != "completed") r.status = "failed";
  return r;
}

void write_sweep_table(const std::vector<SweepRow>& rows, const std::string& csv, const std::string& h5) {
  std::vector<std::string> keys, columns;
  for (const auto& r : rows) {
    for (const auto& [k, _] : r.values)
      if (std::find(keys.begin(), keys.end(), k) == keys.end()) keys.push_back(k);
    for (const auto& [c, _] : r.figures)
      if (std::find(columns.begin(), columns.end(), c) == columns.end()) columns.push_back(c);
  }
  auto value = [](const std::vector<std::pair<std::string, double>>& v, const std::string& k) {
    for (const auto& [name, x] : v)
      if (name == k) return x;
    return std::numeric_limits<double>::quiet_NaN();
  };
  {
    const std::string tmp = csv + ".tmp";
    std::ofstream out(tmp);
    out << "point";
    for (const auto& k : keys) out << "," << k;
    out << ",status,stopped_on";
    for (const auto& c : columns) out << "," << c;
    out << "\n";
    for (const auto& r : rows) {
      out << r.name;
      for (const auto& k : keys) out << "," << fmt::format("{:.17g}", value(r.values, k));
      out << "," << r.status << "," << r.stopped_on;
      for (const auto& c : columns) {
        const double x = value(r.figures, c);
        out << "," << (std::isnan(x) ? std::string() : fmt::format("{:.17g}", x));
      }
      out << "\n";
    }
    out.close();
    if (const auto ec = replace_file(tmp, csv))
      throw IoError(fmt::format("{}: cannot write the table: {}", csv, ec.message()));
  }
  const std::string tmp = h5 + ".tmp";
  {
    h5::File f = h5::File::create(tmp);
    auto g = f.group("points");
    std::string names, statuses, stops;
    for (const auto& r : rows) {
      names += (names.empty() ? "" : "\n") + r.name;
      statuses += (statuses.empty() ? "" : "\n") + r.status;
      stops += (stops.empty() ? "" : "\n") + (r.stopped_on.empty() ? std::string("-") : r.stopped_on);
    }
    g.set_attr("name", names);
    g.set_attr("status", statuses);
    g.set_attr("stopped_on", stops);
    g.set_attr("rows", static_cast<std::int64_t>(rows.size()));
    g.set_attr("grid_keys", fmt::format("{}", fmt::join(keys, " ")));
    for (const auto& k : keys) {
      std::vector<double> col;
      for (const auto& r : rows) col.push_back(value(r.values, k));
      g.create_dataset<double>(k).append(col);
    }
    for (const auto& c : columns) {
      std::vector<double> col;
      for (const auto& r : rows) col.push_back(value(r.figures, c));
      g.create_dataset<double>(c).append(col);
    }
    f.close();
  }
  if (const auto ec = replace_file(tmp, h5))
    throw IoError(fmt::format("{}: cannot write the table: {}", h5, ec.message()));
}

}  // namespace thicken::io
