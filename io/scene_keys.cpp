#include "io/scene_keys.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace thicken::io {

// One line per key; the lambda converts to a plain function pointer to the field.
#define THICKEN_KEY(tbl, name)                                     \
  SceneKey {                                                       \
#tbl, #name, [](Scene & s) -> FieldRef { return &s.tbl.name; } \
  }

const std::vector<SceneKey>& scene_keys() {
  static const std::vector<SceneKey> keys = [] {
    std::vector<SceneKey> k = {
        THICKEN_KEY(system, N),
        THICKEN_KEY(system, L),
        THICKEN_KEY(system, phi),
        THICKEN_KEY(system, seed),
        THICKEN_KEY(system, init),
        THICKEN_KEY(flow, rate),
        THICKEN_KEY(flow, stress),
        THICKEN_KEY(flow, stress_tau),
        THICKEN_KEY(contact, enabled),
        THICKEN_KEY(contact, k0),
        THICKEN_KEY(contact, k),
        THICKEN_KEY(contact, kt_ratio),
        THICKEN_KEY(contact, mu),
        THICKEN_KEY(contact, damping_ratio),
        THICKEN_KEY(lubrication, enabled),
        THICKEN_KEY(lubrication, delta),
        THICKEN_KEY(lubrication, max_gap),
        THICKEN_KEY(lubrication, log_terms),
        THICKEN_KEY(lubrication, pump),
        THICKEN_KEY(lubrication, squeeze_log),
        THICKEN_KEY(repulsion, force),
        THICKEN_KEY(repulsion, length),
        THICKEN_KEY(drag, eta0),
        THICKEN_KEY(drag, rotation),
        THICKEN_KEY(thermal, kT),
        THICKEN_KEY(thermal, lubrication_noise),
        THICKEN_KEY(thermal, noise),
        THICKEN_KEY(integrator, type),
        THICKEN_KEY(integrator, dt),
        THICKEN_KEY(integrator, safety),
        THICKEN_KEY(integrator, dt_error),
        THICKEN_KEY(integrator, dt_settle),
        THICKEN_KEY(integrator, dt_window),
        THICKEN_KEY(integrator, skin),
        THICKEN_KEY(integrator, pair_dissipation),
        THICKEN_KEY(integrator, theta),
        THICKEN_KEY(integrator, solver),
        THICKEN_KEY(integrator, tolerance),
        THICKEN_KEY(integrator, max_iterations),
        THICKEN_KEY(run, strain),
        THICKEN_KEY(run, strain_min),
        THICKEN_KEY(run, progress_every),
        THICKEN_KEY(run, check_dt),
        THICKEN_KEY(run, check_window),
        THICKEN_KEY(run, target_error),
        THICKEN_KEY(run, strain_window),
        THICKEN_KEY(run, target_R_error),
        THICKEN_KEY(run, target_P_error),
        THICKEN_KEY(run, target_S_error),
        THICKEN_KEY(run, target_k),
        THICKEN_KEY(output, file),
        THICKEN_KEY(output, sample_every),
        THICKEN_KEY(output, stress_every),
        THICKEN_KEY(output, checkpoint_every),
        THICKEN_KEY(output, trajectory_every),
        THICKEN_KEY(analysis, enabled),
        THICKEN_KEY(analysis, k),
        THICKEN_KEY(analysis, slab_width),
        THICKEN_KEY(analysis, criterion),
        THICKEN_KEY(analysis, kcore),
        THICKEN_KEY(analysis, sample_every),
        THICKEN_KEY(analysis, queue),
        THICKEN_KEY(analysis, welch_segment),
        THICKEN_KEY(validation, lammps_rotation),
        THICKEN_KEY(validation, boundary_noise),
        THICKEN_KEY(validation, one_body_stresslet),
        THICKEN_KEY(validation, unsymmetrised_xz),
        THICKEN_KEY(validation, gap_clamp),
        THICKEN_KEY(validation, contact_point_flow),
        THICKEN_KEY(validation, friction_cap_with_dashpot),
    };
    for (auto& key : k)
      if (key.table == "integrator" && key.key == "dt") key.auto_zero = true;
    return k;
  }();
  return keys;
}
#undef THICKEN_KEY

const std::vector<std::string_view>& scene_tables() {
  static const std::vector<std::string_view> tables = [] {
    std::vector<std::string_view> t;
    for (const auto& k : scene_keys())
      if (std::find(t.begin(), t.end(), k.table) == t.end()) t.push_back(k.table);
    return t;
  }();
  return tables;
}

const SceneKey* find_scene_key(std::string_view full_name) {
  for (const auto& k : scene_keys())
    if (k.name() == full_name) return &k;
  return nullptr;
}

bool is_scene_table(std::string_view table) {
  const auto& t = scene_tables();
  return std::find(t.begin(), t.end(), table) != t.end();
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

namespace {
constexpr std::size_t kLongestName = 64;  // longer than any table.key: nothing near it
// A suggestion further than this is noise rather than help.
bool close_enough(std::size_t d, std::string_view typed, std::size_t floor) {
  return d <= std::max<std::size_t>(floor, typed.size() / 3);
}
}  // namespace

std::string nearest_scene_key(std::string_view full_name) {
  if (full_name.size() > kLongestName) return "";  // no key is that long (and edit distances cost its length)
  // Compare both the full name and the bare key, so that `N = 5` at the top level or
  // `contact.phi` (right key, wrong table) still find `system.N` / `system.phi`.
  const auto dot = full_name.rfind('.');
  const std::string_view bare = dot == std::string_view::npos ? full_name : full_name.substr(dot + 1);
  // A misspelt table (`anaylsis.k`): the key within the nearest table first, rather than the
  // nearest full name in any table (`contact.k`).
  if (dot != std::string_view::npos && !is_scene_table(full_name.substr(0, dot))) {
    const std::string table = nearest_scene_table(full_name.substr(0, dot));
    std::size_t best = SIZE_MAX;
    std::string best_name;
    for (const auto& k : scene_keys())
      if (k.table == table)
        if (const std::size_t d = edit_distance(bare, k.key); d < best) best = d, best_name = k.name();
    if (!table.empty() && close_enough(best, bare, 2)) return best_name;
  }
  std::size_t best = SIZE_MAX;
  std::string best_name;
  for (const auto& k : scene_keys()) {
    const std::string name = k.name();
    const std::size_t d = std::min(edit_distance(full_name, name), edit_distance(bare, k.key) + 1);
    if (d < best) best = d, best_name = name;
  }
  return close_enough(best, bare, 2) ? best_name : "";
}

std::string nearest_scene_table(std::string_view table) {
  if (table.size() > kLongestName) return "";
  std::size_t best = SIZE_MAX;
  std::string best_name;
  for (auto t : scene_tables()) {
    const std::size_t d = edit_distance(table, t);
    if (d < best) best = d, best_name = std::string(t);
  }
  return close_enough(best, table, 1) ? best_name : "";
}

std::string format_double(double v) {
  std::string s = fmt::format("{}", v);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";  // 'n': inf/nan stay as they are
  return s;
}

std::string one_line(std::string_view s) {
  std::string out;
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f)
      out += fmt::format("\\x{:02x}", static_cast<unsigned>(u));
    else
      out += c;
  }
  return out;
}

std::string toml_quote(std::string_view s) {
  std::string out = "\"";
  for (const char c : s) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\r':
        out += "\\r";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
          out += fmt::format("\\u{:04X}", static_cast<unsigned>(static_cast<unsigned char>(c)));
        else
          out += c;
    }
  }
  out += '"';
  return out;
}

namespace {
std::string int_list(const std::vector<int>& v) { return fmt::format("[{}]", fmt::join(v, ", ")); }
}  // namespace

std::string key_value_toml(const Scene& s, const SceneKey& k) {
  return std::visit(
      [&](auto* p) -> std::string {
        using T = std::remove_pointer_t<decltype(p)>;
        if constexpr (std::is_same_v<T, double>) {
          if (k.auto_zero && *p == 0.0) return "\"auto\"";
          return format_double(*p);
        } else if constexpr (std::is_same_v<T, bool>) {
          return *p ? "true" : "false";
        } else if constexpr (std::is_same_v<T, std::string>) {
          return toml_quote(*p);
        } else if constexpr (std::is_same_v<T, std::vector<int>>) {
          return int_list(*p);
        } else {
          return fmt::format("{}", *p);
        }
      },
      k.ref(s));
}

std::string key_value_text(const Scene& s, const SceneKey& k) {
  const FieldRef ref = k.ref(s);
  if (const auto* str = std::get_if<std::string*>(&ref)) return **str;
  const std::string v = key_value_toml(s, k);
  return v == "\"auto\"" ? "auto" : v;
}

}  // namespace thicken::io
