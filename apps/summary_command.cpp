#include "apps/summary_command.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>

#include "analysis/json.hpp"
#include "engine/errors.hpp"
#include "io/h5.hpp"
#include "io/message_text.hpp"
#include "io/sweep_combined.hpp"
#include "io/sweep_summary.hpp"

namespace thicken::app {

namespace {

struct Run {
  std::string file;
  double strain_min = NAN;
  io::Figures figures;
};

double value(const io::Figures& f, const std::string& name) {
  for (const auto& [c, v] : f)
    if (c == name) return v;
  return NAN;
}

// The figures shown: eta_r, contacts per particle and R_k for every analysed k, in k order.
std::vector<std::string> shown(const std::vector<Run>& runs) {
  std::vector<int> ks;
  for (const auto& r : runs)
    for (const auto& [c, _] : r.figures)
      if (c.starts_with("R_") && c.find_first_not_of("0123456789", 2) == std::string::npos && c.size() > 2)
        if (const int k = std::stoi(c.substr(2)); std::find(ks.begin(), ks.end(), k) == ks.end()) ks.push_back(k);
  std::sort(ks.begin(), ks.end());
  std::vector<std::string> out = {"eta_r", "mean_contacts"};
  for (const int k : ks) out.push_back(fmt::format("R_{}", k));
  return out;
}

// Scene keys that make a state point: all but the seed and what only says how long and what to
// record (run., output., analysis.).
bool is_point_key(const std::string& k) {
  return k.find('.') != std::string::npos && k != io::kSeedKey && !k.starts_with("run.") && !k.starts_with("output.") &&
         !k.starts_with("analysis.");
}

// Several files are combined only as runs of one point: the same /parameters scene keys but the
// seed (an analyze output has none, so outputs of the two commands are never one point's runs).
void check_one_point(const io::h5::File& first, const std::string& first_name, const io::h5::File& f,
                     const std::string& name) {
  const auto a = first.open_group("parameters"), b = f.open_group("parameters");
  auto keys = a.attr_names();
  for (const auto& k : b.attr_names()) keys.push_back(k);
  for (const auto& k : keys) {
    if (!is_point_key(k)) continue;
    const std::string va = a.has_attr(k) ? a.attr_string(k) : "(none)";
    const std::string vb = b.has_attr(k) ? b.attr_string(k) : "(none)";
    if (va != vb)
      throw InputError(
          fmt::format("{}: /parameters {}: {}, but {} has {}: not runs of one point (which may differ in "
                      "{} only)",
                      name, k, vb, first_name, va, io::kSeedKey));
  }
}

std::string text(const io::Figures& f, const std::string& c) {
  const double v = value(f, c), e = value(f, c + "_error");
  if (std::isnan(v)) return "-";
  return std::isnan(e) ? fmt::format("{:.5g}", v) : fmt::format("{:.5g} +- {:.2g}", v, e);
}

void print_line(const std::string& what, const io::Figures& f, const std::vector<std::string>& columns) {
  std::string line = what + ":";
  for (const auto& c : columns)
    line += fmt::format("  {} {}", c == "mean_contacts" ? "contacts/particle" : c, text(f, c));
  std::printf("%s\n", line.c_str());
}

void json_figures(analysis::JsonWriter& w, const io::Figures& f, const std::vector<std::string>& columns) {
  for (const auto& c : columns) w.field(c, value(f, c)).field(c + "_error", value(f, c + "_error"));
}

}  // namespace

int summary_command(const SummaryCommandOptions& opt) {
  std::vector<Run> runs;
  std::vector<io::h5::File> files;
  std::map<std::string, std::string> run_of;  // each run's seed (or analyze's sources): the file that has it
  for (const auto& path : opt.files) {
    files.push_back(io::h5::File::open(path));  // InputError naming it when it is not an HDF5 file
    const auto& f = files.back();
    if (!f.exists("summary") || !f.exists("parameters"))
      throw InputError(
          fmt::format("{}: /summary: none: not the output of thicken run or thicken analyze (or a run "
                      "killed before its end)",
                      path));
    if (files.size() > 1) check_one_point(files.front(), opt.files.front(), f, path);
    // One run given twice (or a copy of it) is not two runs: combined, its error would shrink.
    const auto params = f.open_group("parameters");
    const std::string which = params.has_attr(io::kSeedKey) ? std::string(io::kSeedKey) : "sources";
    if (opt.files.size() > 1 && params.has_attr(which)) {
      const std::string id = params.attr_string(which);
      if (const auto [it, fresh] = run_of.emplace(id, path); !fresh)
        throw InputError(
            fmt::format("{}: /parameters {}: {}, as in {}: the same run twice is not two runs of "
                        "one point (give each {} once)",
                        path, which, io::clip(id), it->second, which == "sources" ? "input" : "seed"));
    }
    const auto s = f.open_group("summary");
    runs.push_back({path, s.has_attr("strain_min") ? s.attr_double("strain_min") : NAN, io::read_run_figures(f)});
  }
  std::vector<const io::Figures*> all;
  for (const auto& r : runs) all.push_back(&r.figures);
  const io::Figures combined = io::combine_runs(all);
  const auto columns = shown(runs);
  if (opt.json) {
    analysis::JsonWriter w(std::cout);
    w.begin_object().key("runs").begin_array();
    for (const auto& r : runs) {
      w.begin_object().field("file", r.file).field("strain_min", r.strain_min);
      json_figures(w, r.figures, columns);
      w.end_object();
    }
    w.end_array().key("combined").begin_object().field("runs", static_cast<std::int64_t>(runs.size()));
    json_figures(w, combined, columns);
    w.end_object().end_object();
    std::cout << "\n";
    return 0;
  }
  for (const auto& r : runs) print_line(fmt::format("{} (strain_min {:g})", r.file, r.strain_min), r.figures, columns);
  if (runs.size() > 1)
    print_line(fmt::format("combined, {} runs (as a sweep combines its seeds)", runs.size()), combined, columns);
  return 0;
}

}  // namespace thicken::app
