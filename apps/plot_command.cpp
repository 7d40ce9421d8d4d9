#include "apps/plot_command.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fmt/format.h>

#include "engine/errors.hpp"

namespace thicken::app {

int plot_command(const std::string& folder, const std::vector<std::string>& args) {
  const std::string python = "/usr/bin/python3";
  const std::string script = std::string(THICKEN_SOURCE_DIR) + "/scripts/plot_study.py";
  std::error_code ec;
  if (!std::filesystem::exists(python, ec))
    throw InputError("/usr/bin/python3: not found (apt-get install python3-matplotlib python3-h5py)");
  if (!std::filesystem::exists(script, ec)) throw InputError(fmt::format("{}: the plotting script is missing", script));
  std::vector<std::string> a = {python, script, folder};
  a.insert(a.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& s : a) argv.push_back(s.data());
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 1;
}

}  // namespace thicken::app
