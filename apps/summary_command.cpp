#include "apps/summary_command.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>

#include "analysis/json.hpp"
#include "analysis/position_rms.hpp"
#include "apps/peer_eta.hpp"
#include "engine/errors.hpp"
#include "io/h5.hpp"
#include "io/message_text.hpp"
#include "io/sweep_combined.hpp"
#include "io/sweep_summary.hpp"
#include "io/trajectory.hpp"
#include "io/window_figures.hpp"

namespace thicken::app {

namespace {

struct Run {
  std::string file;
  double strain_min = NAN, strain_max = INFINITY;
  io::Figures figures;
  double position_rms = NAN;  // from the --reference frame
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
  // a LAMMPS log has no contacts
  const bool contacts = std::any_of(runs.begin(), runs.end(), [](const Run& r) {
    return std::any_of(r.figures.begin(), r.figures.end(), [](const auto& f) { return f.first == "mean_contacts"; });
  });
  std::vector<std::string> out = {"eta_r"};
  if (contacts) out.push_back("mean_contacts");
  for (const int k : ks) out.push_back(fmt::format("R_{}", k));
  return out;
}

void check_options(const SummaryCommandOptions& o) {
  const bool log = !o.stress_log.empty();
  if (o.files.empty() && !log)
    throw InputError("thicken summary: no input: outputs of thicken run or analyze, or --stress-log LOG");
  if (!o.files.empty() && log)
    throw InputError("thicken summary: --stress-log: a log alone, without outputs of thicken (one engine at a time)");
  if (log && !o.rate_given)
    throw InputError("thicken summary: --stress-log: needs --rate (strain = rate * time, eta_r = sxz / (eta0 rate))");
  if (!log && (o.rate_given || o.eta0_given))
    throw InputError(fmt::format("thicken summary: {}: only with --stress-log (a thicken output has its own)",
                                 o.rate_given ? "--rate" : "--eta0"));
  if (o.rate_given && !(o.rate > 0 && std::isfinite(o.rate)))
    throw InputError(fmt::format("thicken summary: --rate: must be a finite shear rate > 0, got {}", o.rate));
  if (!(o.eta0 > 0 && std::isfinite(o.eta0)))
    throw InputError(fmt::format("thicken summary: --eta0: must be a finite viscosity > 0, got {}", o.eta0));
  if (o.strain_min_given && !std::isfinite(o.strain_min))
    throw InputError(fmt::format("thicken summary: --strain-min: must be a finite number, got {}", o.strain_min));
  if (o.strain_max_given && !std::isfinite(o.strain_max))
    throw InputError(fmt::format("thicken summary: --strain-max: must be a finite number, got {}", o.strain_max));
  if (o.strain_min_given && o.strain_max_given && !(o.strain_max > o.strain_min))
    throw InputError(
        fmt::format("thicken summary: --strain-max {:g}: must be above --strain-min {:g}", o.strain_max, o.strain_min));
  if (log && !o.reference.empty())
    throw InputError("thicken summary: --reference: compares thicken trajectories, not a LAMMPS log");
  if (o.frame_given && o.reference.empty())
    throw InputError("thicken summary: --frame: only with --reference (the frame compared)");
}

// The log's eta_r as a run's figures.
Run log_run(const SummaryCommandOptions& o) {
  const PeerEta p =
      peer_eta(o.stress_log, o.rate, o.eta0, {o.strain_min_given ? o.strain_min : -INFINITY, o.strain_max});
  return {o.stress_log,
          o.strain_min_given ? o.strain_min : p.strain.front(),  // without --strain-min: every row
          o.strain_max,
          {{"eta_r", p.mean.mean},
           {"eta_r_error", p.mean.error},
           {"eta_r_n_eff", p.mean.n_eff},
           {"eta_r_converged", p.mean.converged ? 1.0 : 0.0}}};
}

// The run's RMS position difference from the reference frame.
double position_rms(const analysis::Snapshot& reference, const SummaryCommandOptions& o, const std::string& file) {
  const analysis::Snapshot frame = io::read_trajectory_frame(file, o.frame).snap;
  try {
    return analysis::position_rms(reference, frame);
  } catch (const std::invalid_argument& e) {
    throw InputError(fmt::format("{}: --frame {} against --reference {}: {}", file, o.frame, o.reference, e.what()));
  }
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

std::string figures_text(const io::Figures& f, const std::vector<std::string>& columns) {
  std::string line;
  for (const auto& c : columns)
    line += fmt::format("  {} {}", c == "mean_contacts" ? "contacts/particle" : c, text(f, c));
  if (value(f, "eta_r_converged") == 0 && !std::isnan(value(f, "eta_r"))) line += "  (eta_r not converged: run longer)";
  return line;
}

std::string run_text(const Run& r, const std::vector<std::string>& columns, const SummaryCommandOptions& o) {
  std::string line = fmt::format("{} (strain_min {:g}{}):", r.file, r.strain_min,
                                 std::isfinite(r.strain_max) ? fmt::format(", strain_max {:g}", r.strain_max) : "");
  line += figures_text(r.figures, columns);
  if (!o.reference.empty()) line += fmt::format("  position RMS {:.6g} (frame {} of both)", r.position_rms, o.frame);
  return line;
}

void json_figures(analysis::JsonWriter& w, const io::Figures& f, const std::vector<std::string>& columns) {
  for (const auto& c : columns) w.field(c, value(f, c)).field(c + "_error", value(f, c + "_error"));
}

}  // namespace

int summary_command(const SummaryCommandOptions& opt) {
  check_options(opt);
  std::vector<Run> runs;
  if (!opt.stress_log.empty()) runs.push_back(log_run(opt));
  std::vector<io::h5::File> files;
  analysis::Snapshot reference;
  if (!opt.reference.empty()) reference = io::read_trajectory_frame(opt.reference, opt.frame).snap;
  const bool window = opt.strain_min_given || opt.strain_max_given;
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
    Run r{path, s.has_attr("strain_min") ? s.attr_double("strain_min") : NAN, opt.strain_max, {}};
    if (opt.strain_min_given) r.strain_min = opt.strain_min;
    r.figures = window ? io::read_window_figures(f, {std::isnan(r.strain_min) ? -INFINITY : r.strain_min, r.strain_max})
                       : io::read_run_figures(f);
    if (!opt.reference.empty()) r.position_rms = position_rms(reference, opt, path);
    runs.push_back(std::move(r));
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
      if (window) w.field("strain_max", r.strain_max);  // null: to the end
      json_figures(w, r.figures, columns);
      if (!opt.reference.empty()) w.field("position_rms", r.position_rms);
      w.end_object();
    }
    w.end_array().key("combined").begin_object().field("runs", static_cast<std::int64_t>(runs.size()));
    json_figures(w, combined, columns);
    w.end_object().end_object();
    std::cout << "\n";
    return 0;
  }
  for (const auto& r : runs) std::printf("%s\n", run_text(r, columns, opt).c_str());
  if (runs.size() > 1)
    std::printf("combined, %zu runs (as a sweep combines its seeds):%s\n", runs.size(),
                figures_text(combined, columns).c_str());
  return 0;
}

}  // namespace thicken::app
