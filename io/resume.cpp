#include "io/resume.hpp"

#include <fmt/format.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>

#include "engine/errors.hpp"
#include "engine/stress.hpp"
#include "io/scene.hpp"

namespace thicken::io {

namespace {

// cluster_sizes holds (sample, size, count) rows: keep those of samples before `samples`.
void cut_sizes(const h5::Group& g, std::size_t samples) {
  if (!g.exists("cluster_sizes")) return;
  h5::Dataset d = g.open_dataset("cluster_sizes");
  const auto v = d.read<std::int64_t>();
  std::size_t keep = 0;
  while (3 * keep < v.size() && v[3 * keep] < static_cast<std::int64_t>(samples)) ++keep;
  d.truncate(keep);
}

const std::vector<std::string> kKGroupSets = {"percolating",
                                              "percolating_axes",
                                              "percolating_slab",
                                              "percolating_wrap",
                                              "n_kparticles",
                                              "n_clusters",
                                              "P",
                                              "P_k",
                                              "S",
                                              "S_max",
                                              "largest"};

// Every dataset of the output that grows by a row a sample, a snapshot or a frame, with the rows
// the checkpoint recorded for its part (those that exist): what a resume cuts back to, and what the
// output must hold to be continued. k<K> groups (and kcore<K>) are also given to `group`.
void each_row_dataset(const h5::File& f, const RunProgress& p,
                      const std::function<void(const h5::Group&, const std::string&, std::size_t)>& visit,
                      const std::function<void(const h5::Group&, std::size_t)>& group = {}) {
  const auto all = [&](const h5::Group& g, const std::vector<std::string>& names, std::int64_t rows) {
    for (const auto& name : names)
      if (g.exists(name)) visit(g, name, static_cast<std::size_t>(rows));
  };
  if (f.exists("timeseries")) {
    const auto ts = f.open_group("timeseries");
    all(ts, ts.children(), p.timeseries_rows);
  }
  if (f.exists("analysis")) {
    const auto an = f.open_group("analysis");
    all(an, {"strain", "time", "n_contacts", "mean_degree"}, p.analysis_rows);
    for (const auto& name : an.children()) {
      if (!name.starts_with("k")) continue;  // k<K> and kcore<K>
      const auto g = an.open_group(name);
      all(g, kKGroupSets, p.analysis_rows);
      if (group) group(g, static_cast<std::size_t>(p.analysis_rows));
    }
  }
  // The trajectory's elements (H5MD: value, step and time each).
  for (const char* element :
       {"particles/all/position", "particles/all/velocity", "particles/all/image", "particles/all/virial",
        "particles/all/box/edges", "observables/strain", "observables/le_offset"})
    if (f.exists(element)) all(f.open_group(element), {"value", "step", "time"}, p.trajectory_rows);
}

// The rows a continued run keeps hold what a run writes: a nan or inf there (a damaged file) would
// reach its averages. eta_r is nan in every row or in none (no shear, or no solvent: undefined).
bool finite_rows(const h5::File& f, const RunProgress& p) {
  RunProgress rows_of = p;
  rows_of.trajectory_rows = 0;  // frames are checked where they are read (io/trajectory.cpp)
  bool finite = true;
  each_row_dataset(f, rows_of, [&](const h5::Group& g, const std::string& name, std::size_t rows) {
    if (!finite || rows == 0) return;
    const auto v = g.open_dataset(name).read_rows<double>(0, rows);
    finite = std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); }) ||
             (name == "eta_r" && std::all_of(v.begin(), v.end(), [](double x) { return std::isnan(x); }));
  });
  return finite;
}

}  // namespace

Scene load_saved_scene(const std::string& where, const std::string& saved_toml) {
  const auto tmp = std::filesystem::temp_directory_path() / fmt::format("thicken-saved-{}.toml", ::getpid());
  std::ofstream(tmp) << saved_toml;
  try {
    Scene saved = load_scene(tmp.string());
    std::filesystem::remove(tmp);
    return saved;
  } catch (const InputError& e) {
    std::filesystem::remove(tmp);
    std::string why = e.what();  // "<tmp>:line:col: key: reason", or "<tmp>: ..."
    if (why.starts_with(tmp.string())) why = "scene_toml" + why.substr(tmp.string().size());
    throw InputError(fmt::format("{}: {} (the scene it was written with)", where, why));
  }
}

namespace {

// The first key of `keys` (in scene_flat order) whose value differs, preferring one the scene
// `now` was given over one it derived; "" when none differs.
std::string changed_key(const Scene& saved, const Scene& now, const std::function<bool(const std::string&)>& keys,
                        std::string* was, std::string* is) {
  const auto a = scene_flat(saved), b = scene_flat(now);
  std::size_t first = a.size();
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) {
    if (!keys(a[i].first) || a[i].second == b[i].second) continue;
    const bool given = std::find(now.given.begin(), now.given.end(), a[i].first) != now.given.end();
    if (first == a.size() || given) first = i;
    if (given) break;
  }
  if (first == a.size()) return "";
  *was = a[first].second, *is = b[first].second;
  return a[first].first;
}

}  // namespace

void check_same_physics(const std::string& where, const Scene& saved, const Scene& now) {
  std::string was, is;
  const std::string key = changed_key(
      saved, now,
      [](const std::string& k) {
        return !k.starts_with("run.") && !k.starts_with("output.") && !k.starts_with("analysis.");
      },
      &was, &is);
  if (!key.empty())
    throw InputError(
        fmt::format("{}: {}: it was run with {}, the scene now says {}; a continued run keeps the same "
                    "physics",
                    where, key, was, is));
}

void check_same_output_layout(const std::string& where, const Scene& saved, const Scene& now) {
  const bool analysed = saved.analysis.enabled || now.analysis.enabled;
  std::string was, is;
  const std::string key = changed_key(
      saved, now,
      [&](const std::string& k) {
        return k == "output.sample_every" || k == "output.stress_every" || k == "analysis.enabled" ||
               (analysed && (k == "analysis.k" || k == "analysis.kcore" || k == "analysis.criterion" ||
                             k == "analysis.slab_width" || k == "analysis.sample_every"));
      },
      &was, &is);
  if (!key.empty())
    throw InputError(
        fmt::format("{}: {}: its output was written with {}, the scene now says {}; a run continued into "
                    "its own output keeps how that output is sampled and analysed (restore {}, or "
                    "restart into another -o)",
                    where, key, was, is, key));
}

void check_same_results(const std::string& where, const Scene& saved, const Scene& now) {
  std::string was, is;
  const std::string key = changed_key(
      saved, now,
      [](const std::string& k) {
        return ((k.starts_with("run.") && k != "run.progress_every") ||
                (k.starts_with("analysis.") && k != "analysis.queue") || k == "output.sample_every" ||
                k == "output.stress_every");
      },
      &was, &is);
  if (!key.empty())
    throw InputError(
        fmt::format("{}: {}: it was run with {}, the scene now says {}; its results would not be what the scene "
                    "asks (restore {}, or remove the point's .done marker to continue it from its checkpoint)",
                    where, key, was, is, key));
}

bool output_continues(const std::string& path, const RunProgress& p) {
  std::error_code ec;
  if (!p.present || !std::filesystem::exists(path, ec)) return false;
  try {
    const h5::File f = h5::File::open(path);
    if (!f.exists("timeseries/strain")) return false;
    const auto strain = f.read<double>("timeseries/strain");
    const auto rows = static_cast<std::size_t>(p.timeseries_rows);
    if (strain.size() < rows) return false;
    // Every part holds at least the checkpoint's rows (a file cut short by a crash or a disk is
    // not continued), and the analysis and trajectory it recorded are there.
    bool whole = true;
    each_row_dataset(f, p, [&](const h5::Group& g, const std::string& name, std::size_t want) {
      whole = whole && g.open_dataset(name).rows() >= want;
    });
    for (const auto& [name, want] :
         {std::pair{"analysis/strain", p.analysis_rows}, std::pair{"particles/all/position/value", p.trajectory_rows}})
      whole = whole && (want == 0 || f.exists(name));
    return whole && (rows == 0 || strain[rows - 1] == p.last_strain) && finite_rows(f, p);
  } catch (const InputError&) {
    return false;
  }
}

h5::File reopen_output(const std::string& path, const RunProgress& p) {
  h5::File f = h5::File::open_rw(path);
  each_row_dataset(
      f, p, [](const h5::Group& g, const std::string& name, std::size_t rows) { g.open_dataset(name).truncate(rows); },
      cut_sizes);
  f.remove("summary");  // written at the end of the run, from everything
  f.remove("spectrum");
  f.flush();
  return f;
}

SeriesRows read_series(const h5::File& f) {
  const auto ts = f.open_group("timeseries");
  SeriesRows s;
  s.strain = ts.read<double>("strain");
  s.time = ts.read<double>("time");
  s.eta_r = ts.read<double>("eta_r");
  s.overlap = ts.read<double>("max_overlap");
  s.contacts = ts.read<double>("mean_contacts");
  const auto stress = ts.read<double>("stress");
  const std::size_t n = s.strain.size();
  if (stress.size() != 6 * n || s.time.size() != n || s.eta_r.size() != n)
    throw InputError(fmt::format("{}: /timeseries: datasets disagree on the number of samples", f.file_name()));
  for (std::size_t i = 0; i < n; ++i) {
    const double* t = &stress[6 * i];
    s.sxz.push_back(t[XZ]);
    s.n1.push_back(t[XX] - t[ZZ]);
    s.n2.push_back(t[ZZ] - t[YY]);
  }
  return s;
}

std::vector<analysis::SampleResult> read_samples(const h5::File& f, const analysis::AnalysisOptions& options) {
  std::vector<analysis::SampleResult> out;
  if (!f.exists("analysis/strain")) return out;
  const auto an = f.open_group("analysis");
  const auto strain = an.read<double>("strain"), time = an.read<double>("time");
  const auto degree = an.read<double>("mean_degree");
  const auto contacts = an.read<std::int64_t>("n_contacts");
  out.resize(strain.size());
  for (std::size_t s = 0; s < out.size(); ++s) {
    out[s].strain = strain[s], out[s].time = time[s];
    out[s].mean_degree = degree.at(s), out[s].n_contacts = contacts.at(s);
  }
  auto read_set = [&](const std::string& prefix, std::vector<analysis::KResult> analysis::SampleResult::*set) {
    for (const int k : options.k) {
      const auto g = an.open_group(fmt::format("{}{}", prefix, k));
      const auto perc = g.read<std::int64_t>("percolating"), slab = g.read<std::int64_t>("percolating_slab");
      const auto wrap = g.read<std::int64_t>("percolating_wrap"), nk = g.read<std::int64_t>("n_kparticles");
      const auto P = g.read<double>("P"), P_k = g.read<double>("P_k"), S = g.read<double>("S");
      const auto S_max = g.read<double>("S_max");
      for (std::size_t s = 0; s < out.size(); ++s) {
        analysis::KResult r;
        r.k = k;
        r.percolating = perc.at(s) != 0, r.percolating_slab = slab.at(s) != 0, r.percolating_wrap = wrap.at(s) != 0;
        r.n_kparticles = nk.at(s), r.P = P.at(s), r.P_k = P_k.at(s), r.S = S.at(s);
        r.S_max = static_cast<std::int64_t>(S_max.at(s));
        (out[s].*set).push_back(r);
      }
    }
  };
  read_set("k", &analysis::SampleResult::kneighbour);
  if (options.kcore) read_set("kcore", &analysis::SampleResult::kcore);
  return out;
}

}  // namespace thicken::io
