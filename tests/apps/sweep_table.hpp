#pragma once
// A sweep's summary.csv without the columns that measure time, for comparing sweeps bit for bit.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace thicken::testing {

inline std::string table_without_timings(const std::filesystem::path& csv) {
  std::ifstream in(csv);
  std::string header, out;
  std::getline(in, header);
  std::vector<bool> keep;
  std::stringstream hs(header);
  for (std::string c; std::getline(hs, c, ',');) keep.push_back(c != "wall_s" && c != "particle_steps_per_s");
  for (std::string line; std::getline(in, line);) {
    std::stringstream ls(line);
    std::size_t i = 0;
    for (std::string c; std::getline(ls, c, ','); ++i)
      if (i < keep.size() && keep[i]) out += c + ",";
    out += "\n";
  }
  return out;
}

}  // namespace thicken::testing
