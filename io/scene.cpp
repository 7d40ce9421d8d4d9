// Parsing scene files and --set overrides into thicken::Scene (docs/scenes.md).
#include "io/scene.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>

#include "engine/errors.hpp"
#include "io/message_text.hpp"
#include "io/output_path.hpp"
#include "io/scene_keys.hpp"
#include "io/scene_resolve.hpp"
#include "io/toml_nesting.hpp"

namespace thicken::io {
namespace {

[[noreturn]] void fail(const std::string& where, std::string_view key, const std::string& reason) {
  throw InputError(one_line(fmt::format("{}: {}: {}", where, clip(key), reason)));
}

std::string at(const std::string& path, const toml::source_region& r) {
  return fmt::format("{}:{}:{}", path, r.begin.line, r.begin.column);
}

std::string_view type_name(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::table:
      return "a table";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a float";
    case toml::node_type::boolean:
      return "a boolean";
    case toml::node_type::date:
      return "a date";
    case toml::node_type::time:
      return "a time";
    case toml::node_type::date_time:
      return "a date-time";
    default:
      return "nothing";
  }
}

std::string describe(const toml::node& n) {
  if (const auto* s = n.as_string()) return fmt::format("the string \"{}\"", clip(s->get()));
  return std::string(type_name(n));
}

// TOML has no unsigned or 32-bit integers; floats with an integral value (N = 1.35e4) are accepted
// because scientific notation is the natural way to write large counts.
std::optional<std::int64_t> as_integer(const toml::node& n) {
  if (const auto* i = n.as_integer()) return i->get();
  if (const auto* f = n.as_floating_point()) {
    const double v = f->get();
    if (std::isfinite(v) && v == std::floor(v) && std::abs(v) < 9.2e18) return static_cast<std::int64_t>(v);
  }
  return std::nullopt;
}

[[noreturn]] void unknown_key(const std::string& where, const std::string& name) {
  const auto dot = name.find('.');
  const std::string table = dot == std::string::npos ? "" : name.substr(0, dot);
  if (const std::string near = nearest_scene_key(name); !near.empty())
    fail(where, name, fmt::format("unknown key '{}'; did you mean '{}'?", clip(name), near));
  if (is_scene_table(table)) {
    std::vector<std::string> keys;
    for (const auto& k : scene_keys())
      if (k.table == table) keys.emplace_back(k.key);
    fail(where, name, fmt::format("unknown key '{}'; [{}] has {}", clip(name), table, fmt::join(keys, ", ")));
  }
  fail(where, name, fmt::format("unknown key '{}'", clip(name)));
}

// Stores node n into the field of key k. `raw` is the unparsed --set text: a string-valued key
// takes it literally when it does not parse as a TOML string (--set output.file=run1.h5).
void assign(Scene& s, const SceneKey& k, const toml::node& n, const std::string& where, const std::string* raw) {
  const std::string name = k.name();
  auto need_integer = [&]() -> std::int64_t {
    if (auto v = as_integer(n)) return *v;
    fail(where, name, fmt::format("expected an integer, got {}", describe(n)));
  };
  std::visit(
      [&](auto* p) {
        using T = std::remove_pointer_t<decltype(p)>;
        if constexpr (std::is_same_v<T, std::int64_t>) {
          *p = need_integer();
        } else if constexpr (std::is_same_v<T, std::uint64_t>) {
          const std::int64_t v = need_integer();
          if (v < 0) fail(where, name, fmt::format("must be >= 0, got {}", v));
          *p = static_cast<std::uint64_t>(v);
        } else if constexpr (std::is_same_v<T, int>) {
          const std::int64_t v = need_integer();
          if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max())
            fail(where, name, fmt::format("{} does not fit in a 32-bit integer", v));
          *p = static_cast<int>(v);
        } else if constexpr (std::is_same_v<T, double>) {
          if (const auto* str = n.as_string(); str && k.auto_zero) {
            if (str->get() != "auto")
              fail(where, name, fmt::format("expected a number or \"auto\", got \"{}\"", clip(str->get())));
            *p = 0.0;
            return;
          }
          const auto v = n.value<double>();  // integers convert
          if (!v || !(n.is_floating_point() || n.is_integer()))
            fail(where, name,
                 fmt::format("expected a number{}, got {}", k.auto_zero ? " or \"auto\"" : "", describe(n)));
          if (!std::isfinite(*v)) fail(where, name, "must be a finite number");
          *p = *v;
        } else if constexpr (std::is_same_v<T, bool>) {
          const auto* b = n.as_boolean();
          if (!b) fail(where, name, fmt::format("expected true or false, got {}", describe(n)));
          *p = b->get();
        } else if constexpr (std::is_same_v<T, std::string>) {
          if (const auto* str = n.as_string())
            *p = str->get();
          else if (raw)
            *p = *raw;
          else
            fail(where, name, fmt::format("expected a string, got {}", describe(n)));
        } else if constexpr (std::is_same_v<T, std::vector<int>>) {
          std::vector<int> out;
          auto push = [&](const toml::node& e) {
            const auto v = as_integer(e);
            if (!v || *v < std::numeric_limits<int>::min() || *v > std::numeric_limits<int>::max())
              fail(where, name, fmt::format("expected an array of integers, got an element that is {}", describe(e)));
            out.push_back(static_cast<int>(*v));
          };
          if (const auto* arr = n.as_array())
            for (const auto& e : *arr) push(e);
          else if (as_integer(n))
            push(n);  // `--set analysis.k=4` means [4]
          else
            fail(where, name, fmt::format("expected an array of integers, got {}", describe(n)));
          *p = std::move(out);
        }
      },
      k.ref(s));
}

struct Entry {
  std::string name;
  const toml::node* node;
  toml::source_region where;
  toml::source_region key_where;
};

toml::table parse_file(const std::string& path) {
  namespace fs = std::filesystem;
  check_path_text(path, "scene file");
  std::error_code ec;
  if (!fs::exists(path, ec))
    throw InputError(fmt::format("{}: scene file not found (looked for {}, from the working directory {})", path,
                                 fs::absolute(path, ec).lexically_normal().string(), fs::current_path(ec).string()));
  if (fs::is_directory(path, ec)) throw InputError(fmt::format("{}: is a directory, not a scene file", path));
  check_regular_input(path, "the scene file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(fmt::format("{}: cannot open scene file for reading", path));
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  check_toml_nesting(text, path);  // before toml++, which recurses once per level
  try {
    return toml::parse(text, path);
  } catch (const toml::parse_error& e) {
    throw InputError(
        one_line(fmt::format("{}: TOML syntax error: {}", at(path, e.source()), clip(e.description(), 240))));
  }
}

void read_file_into(Scene& s, const std::string& path, detail::Origins& given) {
  const toml::table root = parse_file(path);
  // Collect first, then report in file order (toml++ iterates tables sorted by name).
  std::vector<Entry> entries;
  for (const auto& [tkey, tnode] : root) {
    const std::string tname(tkey.str());
    const auto* table = tnode.as_table();
    if (!table) {
      if (is_scene_table(tname))
        fail(at(path, tkey.source()), tname, fmt::format("expected a table [{}], got {}", tname, describe(tnode)));
      entries.push_back({tname, &tnode, tnode.source(), tkey.source()});
      continue;
    }
    if (!is_scene_table(tname)) {
      const std::string near = nearest_scene_table(tname);
      fail(at(path, tkey.source()), tname,
           near.empty() ? fmt::format("unknown table '{}'; tables are {}", clip(tname), fmt::join(scene_tables(), ", "))
                        : fmt::format("unknown table '{}'; did you mean '{}'?", clip(tname), near));
    }
    for (const auto& [key, node] : *table)
      entries.push_back({tname + "." + std::string(key.str()), &node, node.source(), key.source()});
  }
  std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
    const auto& x = a.key_where.begin;
    const auto& y = b.key_where.begin;
    return x.line != y.line ? x.line < y.line : x.column < y.column;
  });
  for (const auto& e : entries) {
    const SceneKey* k = find_scene_key(e.name);
    if (!k) unknown_key(at(path, e.key_where), e.name);
    const std::string where = at(path, e.where);
    assign(s, *k, *e.node, where, nullptr);
    given[e.name] = {where, true};
  }
}

std::string trim(std::string_view v) {
  const auto b = v.find_first_not_of(" \t");
  if (b == std::string_view::npos) return "";
  const auto e = v.find_last_not_of(" \t");
  return std::string(v.substr(b, e - b + 1));
}

// Whether s is valid UTF-8 (what TOML strings must be, so that the resolved scene loads again).
bool valid_utf8(std::string_view s) {
  for (std::size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    const int len = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xe ? 3 : (c >> 3) == 0x1e ? 4 : 0;
    if (len == 0 || i + len > s.size()) return false;
    for (int k = 1; k < len; ++k)
      if ((static_cast<unsigned char>(s[i + k]) >> 6) != 0x2) return false;
    i += len;
  }
  return true;
}

void apply_override(Scene& s, const std::string& text, detail::Origins& given) {
  const std::string where = "--set " + clip(text);
  if (!valid_utf8(text))
    throw InputError(one_line(fmt::format("{}: not valid UTF-8 text (TOML values must be)", where)));
  const auto eq = text.find('=');
  if (eq == std::string::npos) throw InputError(one_line(fmt::format("{}: expected --set table.key=value", where)));
  const std::string name = trim(std::string_view(text).substr(0, eq));
  const std::string value = trim(std::string_view(text).substr(eq + 1));
  const SceneKey* k = find_scene_key(name);
  if (!k) unknown_key(where, name);
  // The value is TOML (5, 1e-3, true, "x", [2,3]); anything that is not, is a bare string.
  std::optional<toml::table> parsed;
  check_toml_nesting("v = " + value, where);
  try {
    parsed = toml::parse("v = " + value);
  } catch (const toml::parse_error&) {
  }
  if (parsed && parsed->size() == 1 && parsed->get("v")) {
    assign(s, *k, *parsed->get("v"), where, &value);
  } else {
    const toml::value<std::string> bare(value);
    assign(s, *k, bare, where, &value);
  }
  given[name] = {where, false};
}

}  // namespace

Scene load_scene(const std::string& path, const std::vector<std::string>& overrides) {
  Scene s;
  detail::Origins given;
  if (!path.empty()) {
    read_file_into(s, path, given);
    s.source = path;
  }
  for (const auto& o : overrides) apply_override(s, o, given);
  for (const auto& [key, _] : given) s.given.push_back(key);
  detail::resolve_scene(s, given, path);
  return s;
}

}  // namespace thicken::io
