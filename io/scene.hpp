#pragma once
// Scene files: TOML in, the typed thicken::Scene out, and the resolved scene back out as TOML (for
// the output file and for reruns). Keys and ranges: docs/scenes.md.
#include <string>
#include <utility>
#include <vector>

#include "engine/params.hpp"

namespace thicken::io {

// Reads a scene file, applies `table.key=value` overrides (from `--set`) after it, resolves derived
// values (N / L / phi, relative init paths, the data file's atom count and box) and validates every
// range. An empty path means "defaults only". Throws thicken::InputError with one line
// `<where>: <key>: <reason>`, where <where> is `file:line:col`, `--set table.key=value` or the file.
Scene load_scene(const std::string& path, const std::vector<std::string>& overrides = {});

// The fully resolved scene as a TOML document (every key, defaults filled in); load_scene of it
// gives back the same Scene.
std::string scene_to_toml(const Scene& scene);

// Physics a scene asks for that runs but breaks the model (model.md), one line each naming the key;
// the run prints them and records them in /parameters. Empty for the paper's model.
std::vector<std::string> scene_warnings(const Scene& scene);

// ("table.key", value as text) for every key, in scene_keys() order, for HDF5 attributes.
std::vector<std::pair<std::string, std::string>> scene_flat(const Scene& scene);

}  // namespace thicken::io
