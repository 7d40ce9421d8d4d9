#include "io/sweep_file.hpp"

#include <fmt/format.h>

#include <toml++/toml.h>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "engine/errors.hpp"
#include "io/message_text.hpp"
#include "io/scene.hpp"
#include "io/scene_keys.hpp"

namespace thicken::io {

namespace {

namespace fs = std::filesystem;

[[noreturn]] void fail(const std::string& file, const std::string& key, const std::string& why) {
  throw InputError(fmt::format("{}: {}: {}", file, key, why));
}

// A scene value as --set text: strings quoted and escaped (a quote in one must not end it early and
// leave the rest to be read as TOML), numbers and booleans as TOML writes them.
std::string as_set_value(const toml::node& n, const std::string& file, const std::string& key) {
  if (const auto* s = n.as_string()) return toml_quote(s->get());
  if (const auto* i = n.as_integer()) return std::to_string(i->get());
  if (const auto* d = n.as_floating_point()) return fmt::format("{:.17g}", d->get());
  if (const auto* b = n.as_boolean()) return b->get() ? "true" : "false";
  if (const auto* a = n.as_array()) {
    std::string out = "[";
    for (std::size_t i = 0; i < a->size(); ++i) out += (i ? ", " : "") + as_set_value(*a->get(i), file, key);
    return out + "]";
  }
  fail(file, key, "expected a number, string, boolean or array");
}

// "a.b" for nested tables ([set] flow.rate = 1 is the table flow with key rate).
template <class F>
void each_leaf(const toml::table& t, const std::string& prefix, F&& f) {
  for (const auto& [k, node] : t) {
    const std::string key = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (const auto* sub = node.as_table())
      each_leaf(*sub, key, f);
    else
      f(key, node);
  }
}

// each_leaf over [set], [grid] or [zip], refusing a key given twice: "flow.rate" = 1 (one quoted
// key) and [set.flow] rate = 2 (a table) are both flow.rate, and the second would silently win.
template <class F>
void each_key_once(const toml::table& t, const std::string& file, const std::string& table, F&& f) {
  std::set<std::string> seen;
  each_leaf(t, "", [&](const std::string& key, const toml::node& n) {
    if (!seen.insert(key).second)
      fail(file, table + "." + clip(key),
           fmt::format("given twice (as the quoted key \"{}\" and in a table [{}.{}]); give it once", clip(key), table,
                       clip(key.substr(0, key.rfind('.')))));
    f(key, n);
  });
}

// A value in a point's name: %g where that reads back as the same number, else the shortest text
// that does, so that two values never share a name (seeds 1000001 and 1000002 are not "1e+06").
std::string value_text(double v) {
  const std::string g = fmt::format("{:g}", v);
  double back = 0;  // from_chars, not stod: stod throws on a subnormal such as 1e-320
  const auto [end, ec] = std::from_chars(g.data(), g.data() + g.size(), back);
  return ec == std::errc() && end == g.data() + g.size() && back == v ? g : fmt::format("{}", v);
}

// A [grid] or [zip] list: finite numbers.
std::vector<double> number_list(const toml::node& n, const std::string& file, const std::string& key) {
  const auto* a = n.as_array();
  if (!a || a->empty()) fail(file, key, "expected a non-empty list of numbers");
  std::vector<double> values;
  for (const auto& e : *a) {
    const auto v = e.value<double>();
    if (!v || !std::isfinite(*v) || e.is_boolean()) fail(file, key, "every value must be a finite number");
    values.push_back(*v);
  }
  return values;
}

// [refine]: its key must be one the sweep varies, and a number, else the refinement has no series.
SweepRefine read_refine(const toml::node* node, const SweepSpec& s, const std::string& path) {
  const auto* t = node ? node->as_table() : nullptr;
  if (!t) fail(path, "refine", "expected a table [refine] with key, by, threshold and rounds");
  for (const auto& [k, _] : *t)
    if (const std::string key(k.str());
        key != "key" && key != "by" && key != "threshold" && key != "rounds" && key != "per_round")
      fail(path, "refine." + key, "unknown key (known: key, by, threshold, rounds, per_round)");
  SweepRefine r;
  const auto* key = (*t)["key"].as_string();
  if (!key) fail(path, "refine.key", "required: the [grid] or [zip] key to refine (a string, e.g. \"flow.rate\")");
  r.key = key->get();
  bool varied = false;
  for (const auto* keys : {&s.grid, &s.zip})
    for (const auto& [k, _] : *keys) varied = varied || k == r.key;
  if (!varied) fail(path, "refine.key", fmt::format("'{}' is not a key of [grid] or [zip]", r.key));
  const auto* by = (*t)["by"].as_string();
  if (!by || by->get().empty())
    fail(path, "refine.by", "required: the column of the sweep's table that decides (a string, e.g. \"R_4\")");
  r.by = by->get();
  const auto threshold = (*t)["threshold"].value<double>();
  if (!threshold || !(*threshold > 0) || !std::isfinite(*threshold) || (*t)["threshold"].is_boolean())
    fail(path, "refine.threshold",
         "required: the change of `by` between neighbours that gets a point between them (> 0)");
  r.threshold = *threshold;
  if (t->contains("rounds")) {
    const auto* n = (*t)["rounds"].as_integer();
    if (!n || n->get() < 1 || n->get() > 8) fail(path, "refine.rounds", "expected a whole number from 1 to 8");
    r.rounds = static_cast<int>(n->get());
  }
  if (t->contains("per_round")) {
    const auto* n = (*t)["per_round"].as_integer();
    if (!n || n->get() < 1 || n->get() > 1000) fail(path, "refine.per_round", "expected a whole number from 1 to 1000");
    r.per_round = static_cast<int>(n->get());
  }
  return r;
}

}  // namespace

SweepSpec read_sweep(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InputError(fmt::format("{}: sweep file not found", path));
  if (fs::is_directory(path, ec)) throw InputError(fmt::format("{}: is a directory, not a sweep file", path));
  toml::table root;
  try {
    std::ifstream in(path, std::ios::binary);
    root = toml::parse(in, path);
  } catch (const toml::parse_error& e) {
    throw InputError(fmt::format("{}:{}:{}: TOML syntax error: {}", path, e.source().begin.line,
                                 e.source().begin.column, e.description()));
  }
  SweepSpec s;
  s.file = path;
  const fs::path dir = fs::path(path).parent_path();
  static const std::set<std::string> known = {"scene", "output", "jobs", "threads", "checkpoint_every",
                                              "set",   "grid",   "zip",  "refine"};
  for (const auto& [k, node] : root)
    if (!known.count(std::string(k.str())))
      fail(path, std::string(k.str()),
           "unknown key (known: scene, output, jobs, threads, checkpoint_every, [set], [grid], [zip], [refine])");
  const auto* scene = root["scene"].as_string();
  if (!scene) fail(path, "scene", "required: the base scene file (a string)");
  s.scene = (dir / scene->get()).lexically_normal().string();
  if (!fs::exists(s.scene, ec)) fail(path, "scene", fmt::format("'{}' not found", s.scene));
  const auto* out = root["output"].as_string();
  if (root.contains("output") && !out) fail(path, "output", "expected a folder name (a string)");
  s.output = (dir / (out ? out->get() : fs::path(path).stem().string() + "-points")).lexically_normal().string();
  auto count = [&](const char* key, int& into) {
    if (!root.contains(key)) return;
    const auto* v = root[key].as_integer();
    if (!v || v->get() < 1 || v->get() > 4096) fail(path, key, "expected a whole number >= 1");
    into = static_cast<int>(v->get());
  };
  count("jobs", s.jobs);
  count("threads", s.threads);
  if (root.contains("checkpoint_every")) {
    const auto c = root["checkpoint_every"].value<double>();
    if (!c || !(*c > 0) || !std::isfinite(*c)) fail(path, "checkpoint_every", "expected a strain > 0");
    s.checkpoint_every = *c;
  }
  if (root.contains("set")) {
    const auto* t = root["set"].as_table();
    if (!t) fail(path, "set", "expected a table [set] of scene keys");
    each_key_once(*t, path, "set", [&](const std::string& key, const toml::node& n) {
      s.sets.push_back(key + "=" + as_set_value(n, path, "set." + key));
    });
  }
  // A key varied in [grid] or [zip] is given nowhere else.
  auto once = [&](const std::string& table, const std::string& key) {
    for (const auto& set : s.sets)
      if (set.compare(0, key.size() + 1, key + "=") == 0)
        fail(path, table + "." + key, fmt::format("is also in [set] ({}); give it in one place", set));
    for (const auto& [other, _] : s.zip)
      if (other == key) fail(path, table + "." + key, "is also in [zip]; give it in one place");
  };
  if (root.contains("zip")) {
    const auto* zip = root["zip"].as_table();
    if (!zip || zip->empty()) fail(path, "zip", "expected a table [zip] of scene keys, each a list of one length");
    each_key_once(*zip, path, "zip", [&](const std::string& key, const toml::node& n) {
      std::vector<double> values = number_list(n, path, "zip." + key);
      if (!s.zip.empty() && values.size() != s.zip.front().second.size())
        fail(path, "zip." + key,
             fmt::format("has {} values, zip.{} has {}: the lists of [zip] are varied together and need one length",
                         values.size(), s.zip.front().first, s.zip.front().second.size()));
      once("zip", key);
      s.zip.emplace_back(key, std::move(values));
    });
    if (s.zip.empty()) fail(path, "zip", "expected a table [zip] of scene keys, each a list of one length");
    std::set<std::vector<double>> entries;
    for (std::size_t e = 0; e < s.zip.front().second.size(); ++e) {
      std::vector<double> entry;
      for (const auto& [_, values] : s.zip) entry.push_back(values[e]);
      if (!entries.insert(entry).second) fail(path, "zip", fmt::format("entry {} is listed twice", e + 1));
    }
  }
  const auto* grid = root["grid"].as_table();
  if (root.contains("grid") && (!grid || grid->empty()))
    fail(path, "grid", "expected a table [grid] of scene keys, each a list of values");
  if (!grid && s.zip.empty())
    fail(path, "grid", "required: a table [grid] (or [zip]) of scene keys, each a list of values");
  if (grid)
    each_key_once(*grid, path, "grid", [&](const std::string& key, const toml::node& n) {
      std::vector<double> values = number_list(n, path, "grid." + key);
      std::set<double> seen(values.begin(), values.end());
      if (seen.size() != values.size()) fail(path, "grid." + key, "a value is listed twice");
      once("grid", key);
      s.grid.emplace_back(key, std::move(values));
    });
  if (s.grid.empty() && s.zip.empty())  // e.g. a [grid.flow] table with no keys
    fail(path, "grid", "required: a table [grid] (or [zip]) of scene keys, each a list of values");
  if (root.contains("refine")) s.refine = read_refine(root.get("refine"), s, path);
  // Every point is a scene validated before the sweep starts: refuse a grid too large to list
  // (a typo such as 1000 values per key) quickly rather than expanding it for minutes.
  double points = s.zip.empty() ? 1 : double(s.zip.front().second.size());
  for (const auto& [key, values] : s.grid) points *= double(values.size());
  if (points > kMaxSweepPoints)
    fail(path, "grid",
         fmt::format("{:.0f} points is more than {} in one sweep; split it into several sweep files", points,
                     kMaxSweepPoints));
  return s;
}

SweepPoint make_point(const SweepSpec& spec, const std::vector<std::pair<std::string, double>>& values) {
  // short names for the point names: the key's last part, unless two keys share it
  std::map<std::string, int> uses;
  for (const auto* keys : {&spec.zip, &spec.grid})
    for (const auto& [key, _] : *keys) ++uses[key.substr(key.rfind('.') + 1)];
  SweepPoint p;
  p.sets = spec.sets;
  for (const auto& [key, v] : values) {
    p.values.emplace_back(key, v);
    p.sets.push_back(fmt::format("{}={:.17g}", key, v));
    const std::string shorter = key.substr(key.rfind('.') + 1);
    p.name += (p.name.empty() ? "" : "_") + (uses[shorter] > 1 ? key : shorter) + "-" + value_text(v);
  }
  if (p.name.size() > kMaxPointName)
    throw InputError(fmt::format(
        "{}: point {}: its name is {} bytes, more than {}: its files ({}.h5.ckpt.tmp.lock) would pass the system's "
        "255 bytes for a file name; vary fewer keys in one sweep, or give values with fewer digits",
        spec.file, clip(p.name), p.name.size(), kMaxPointName, clip(p.name, 40)));
  try {
    p.scene = load_scene(spec.scene, p.sets);
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: point {}: {}", spec.file, p.name, e.what()));
  }
  return p;
}

std::vector<SweepPoint> expand_sweep(const SweepSpec& spec) {
  std::vector<SweepPoint> points;
  std::map<std::string, std::size_t> named;  // a name's first point, for the refusal of a second
  const std::size_t entries = spec.zip.empty() ? 1 : spec.zip.front().second.size();
  for (std::size_t e = 0; e < entries; ++e) {
    std::vector<std::size_t> idx(spec.grid.size(), 0);
    for (;;) {
      std::vector<std::pair<std::string, double>> values;
      for (const auto& [key, list] : spec.zip) values.emplace_back(key, list[e]);
      for (std::size_t g = 0; g < spec.grid.size(); ++g)
        values.emplace_back(spec.grid[g].first, spec.grid[g].second[idx[g]]);
      SweepPoint p = make_point(spec, values);
      if (const auto [it, fresh] = named.emplace(p.name, points.size()); !fresh)
        throw InputError(fmt::format("{}: point {}: has the name of point {}; every point needs a name of its own",
                                     spec.file, points.size(), it->second));
      points.push_back(std::move(p));
      std::size_t g = spec.grid.size();  // odometer, last key fastest
      while (g > 0 && ++idx[g - 1] == spec.grid[g - 1].second.size()) idx[--g] = 0;
      if (g == 0) break;
    }
  }
  return points;
}

}  // namespace thicken::io
