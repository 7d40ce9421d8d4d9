#pragma once
// Checks of option text shared by the commands' CLI11 options.
#include <CLI/CLI.hpp>

#include <string>

namespace thicken::app {

// An option given as '' is refused, not read as not given or as 0: CLI11 turns '' into a number's
// 0, and `-o ''` or `--point ''` into the default (thicken.h5 in the working folder, every point).
inline CLI::Validator not_empty() {
  return CLI::Validator([](std::string& v) { return v.empty() ? std::string("an empty value ('')") : std::string(); },
                        "");
}

}  // namespace thicken::app
