// The resolved scene back out: TOML for reruns and the output file, flat text for HDF5 attributes.
#include <fmt/format.h>

#include <algorithm>

#include "io/scene.hpp"
#include "io/scene_keys.hpp"

namespace thicken::io {

std::string scene_to_toml(const Scene& scene) {
  // The source goes into a comment: a newline in it would end the comment early.
  std::string source = scene.source;
  std::replace(source.begin(), source.end(), '\n', ' ');
  std::string out = fmt::format(
      "# Resolved thicken scene (every key, defaults filled in; from {}).\n"
      "# N, L and phi are all written and agree; system.init is an absolute path.\n",
      source);
  std::string_view table;
  for (const auto& k : scene_keys()) {
    if (k.table != table) {
      table = k.table;
      out += fmt::format("\n[{}]\n", table);
    }
    out += fmt::format("{} = {}\n", k.key, key_value_toml(scene, k));
  }
  return out;
}

std::vector<std::pair<std::string, std::string>> scene_flat(const Scene& scene) {
  std::vector<std::pair<std::string, std::string>> out;
  out.reserve(scene_keys().size());
  for (const auto& k : scene_keys()) out.emplace_back(k.name(), key_value_text(scene, k));
  return out;
}

}  // namespace thicken::io
