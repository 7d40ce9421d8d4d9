#pragma once
// Running the thicken executable from a command-line test, and a scratch folder per test file.
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <string>

#include "tests/shell.hpp"

namespace thicken::testing {

// `thicken args`: its exit code, and stdout and stderr together.
inline Result sh(const std::string& args) {
  return shell(std::string(THICKEN_BINARY_DIR) + "/thicken " + args + " 2>&1");
}

// `thicken args`, killed with SIGKILL after `seconds` if it is still running: its exit code, 137
// when killed (coreutils' timeout). The kill-and-resume tests. `out` (if given) receives what it
// printed, so that an attempt that ends otherwise can say why.
inline int run_killed_after(double seconds, const std::string& args, std::string* out = nullptr) {
  const std::string cmd = "timeout -s KILL " + std::to_string(seconds) + " " + std::string(THICKEN_BINARY_DIR) +
                          "/thicken " + args + (out ? " 2>&1" : " > /dev/null 2>&1");
  FILE* p = popen(cmd.c_str(), "r");
  char buf[4096];
  while (std::size_t n = std::fread(buf, 1, sizeof buf, p))
    if (out) out->append(buf, n);
  const int status = pclose(p);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// The temporary folder `folder` of this build: worktrees (and their builds) that run the same tests
// at once must not share run outputs, locks and sweep folders.
inline std::filesystem::path scratch_folder(const std::string& folder) {
  const std::size_t build = std::hash<std::string>{}(THICKEN_BINARY_DIR) % 0x10000;
  return std::filesystem::temp_directory_path() / (folder + "-" + std::to_string(build));
}

// `name` inside the temporary folder `folder`, which is created.
inline std::filesystem::path scratch_path(const std::string& folder, const std::string& name) {
  const std::filesystem::path dir = scratch_folder(folder);
  std::filesystem::create_directories(dir);
  return dir / name;
}

}  // namespace thicken::testing
