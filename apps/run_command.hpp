#pragma once
#include <string>
#include <vector>

namespace thicken::app {

struct RunOptions {
  std::string scene;              // path to the scene file
  std::vector<std::string> sets;  // --set table.key=value
  std::string output;             // -o: overrides output.file
  std::string restart;            // --restart: continue from this checkpoint
  int threads = 0;                // 0 = OpenMP default
  bool quiet = false;
};

// `thicken run`: returns the process exit code (conventions.md: 0, 2 bad input, 3 numerical failure).
int run_command(const RunOptions& opt);

}  // namespace thicken::app
