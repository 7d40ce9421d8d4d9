#pragma once
// The one table of scene keys: name, type and where the value lives in thicken::Scene. Loading,
// writing, flattening, suggestions for misspelt keys and the docs test all walk this table, so a key
// added to engine/params.hpp needs exactly one line here (scene_keys.cpp).
#include <cstdint>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "engine/params.hpp"

namespace thicken::io {

// A pointer to the field a key fills; the alternative is the key's type.
using FieldRef = std::variant<std::int64_t*, std::uint64_t*, int*, double*, bool*, std::string*, std::vector<int>*>;

struct SceneKey {
  std::string_view table;
  std::string_view key;
  FieldRef (*field)(Scene&);
  bool auto_zero = false;  // accepts the string "auto", stored as 0 (integrator.dt)

  std::string name() const { return std::string(table) + "." + std::string(key); }
  FieldRef ref(Scene& s) const { return field(s); }
  FieldRef ref(const Scene& s) const { return field(const_cast<Scene&>(s)); }
};

// Every key, in the order of docs/scenes.md and of scene_to_toml.
const std::vector<SceneKey>& scene_keys();
// The table names, in order.
const std::vector<std::string_view>& scene_tables();
// nullptr when "table.key" is not a scene key.
const SceneKey* find_scene_key(std::string_view full_name);
bool is_scene_table(std::string_view table);
// The known name nearest to a misspelt "table.key" (or bare table) by edit distance, or "" when
// nothing is close enough to be a useful hint.
std::string nearest_scene_key(std::string_view full_name);
std::string nearest_scene_table(std::string_view table);

// Levenshtein distance, case-sensitive (k0 vs kO is one substitution).
std::size_t edit_distance(std::string_view a, std::string_view b);

// The value of a key as TOML text (strings quoted and escaped; dt = 0 as "auto").
std::string key_value_toml(const Scene& s, const SceneKey& k);
// The value as plain text for HDF5 attributes (strings unquoted).
std::string key_value_text(const Scene& s, const SceneKey& k);

// Shortest text that reads back to the same double, always with a '.' or exponent so that TOML
// reads it as a float.
std::string format_double(double v);
// The text with control characters (a newline in a --set value or a TOML string) written as \xNN,
// so that an error message quoting it stays one line.
std::string one_line(std::string_view s);
// A TOML basic string literal with the required escapes.
std::string toml_quote(std::string_view s);

}  // namespace thicken::io
