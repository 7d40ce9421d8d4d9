#pragma once
// A shell command run from a test: its exit code and what it printed on stdout (add 2>&1 for
// stderr too).
#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace thicken::testing {

struct Result {
  int code;
  std::string out;
};

inline Result shell(const std::string& cmd) {
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  char buf[4096];
  while (std::size_t n = std::fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  const int status = pclose(p);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

}  // namespace thicken::testing
