#pragma once
// A number of the JSON that thicken prints (`summary --json`, `analyze --json`: `"key":value`, no
// spaces) by its key: the first after the text `after` (e.g. "\"combined\""), NaN for null; a test
// failure when the key is not there.
#include <gtest/gtest.h>

#include <cmath>
#include <regex>
#include <string>

namespace thicken::testing {

inline double json_field(const std::string& json, const std::string& key, const std::string& after = "") {
  const std::size_t from = after.empty() ? 0 : json.find(after);
  const std::string tail = from == std::string::npos ? std::string() : json.substr(from);
  std::smatch m;
  if (!std::regex_search(tail, m, std::regex("\"" + key + "\":([-0-9.eE+]+|null)"))) {
    ADD_FAILURE() << key << " (after " << after << ") not in " << json;
    return NAN;
  }
  return m[1] == "null" ? NAN : std::stod(m[1]);
}

}  // namespace thicken::testing
