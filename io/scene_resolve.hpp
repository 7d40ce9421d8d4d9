#pragma once
// Internal to io/scene*.cpp: the step after parsing that derives values and checks ranges, with
// where each key came from so that an error can point at it.
#include <map>
#include <string>

#include "engine/params.hpp"

namespace thicken::io::detail {

struct Origin {
  std::string where;       // "file:line:col" or "--set table.key=value"
  bool from_file = false;  // relative paths resolve against the scene's folder, else the cwd
};
using Origins = std::map<std::string, Origin>;  // only the keys that were given

// Derives N / L / phi and the init path, then validates; throws InputError naming the key.
void resolve_scene(Scene& scene, const Origins& given, const std::string& scene_path);

}  // namespace thicken::io::detail
