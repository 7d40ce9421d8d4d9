#include "apps/plot_command.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <fmt/format.h>
#include <filesystem>

#include "engine/errors.hpp"

namespace thicken::app {

namespace {

// Where an installed thicken keeps plot_study.py, relative to its bin/ (cmake/thickenInstall.cmake).
#ifndef THICKEN_DATA_FROM_BIN
#define THICKEN_DATA_FROM_BIN "../share/thicken"
#endif

// The script beside this executable when it is installed, else the one of the source tree it was
// built from: an installed thicken runs the script installed with it.
std::string plot_script() {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = exe.parent_path() / THICKEN_DATA_FROM_BIN / "plot_study.py";
    if (fs::exists(installed, ec)) return installed.lexically_normal().string();
  }
  const std::string source = std::string(THICKEN_SOURCE_DIR) + "/scripts/plot_study.py";
  if (fs::exists(source, ec)) return source;
  throw InputError(fmt::format("{}: the plotting script is missing (and no {}/plot_study.py beside the executable)",
                               source, THICKEN_DATA_FROM_BIN));
}

}  // namespace

int plot_command(const std::string& folder, const std::vector<std::string>& args) {
  const std::string python = "/usr/bin/python3";
  std::error_code ec;
  if (!std::filesystem::exists(python, ec))
    throw InputError("/usr/bin/python3: not found (apt-get install python3-matplotlib python3-h5py)");
  const std::string script = plot_script();
  std::vector<std::string> a = {python, script, folder};
  a.insert(a.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& s : a) argv.push_back(s.data());
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    // Fig. 5 exports its frame with this same executable (`thicken export ovito`).
    std::error_code link_ec;
    const auto self = std::filesystem::read_symlink("/proc/self/exe", link_ec);
    if (!link_ec) ::setenv("THICKEN_EXE", self.c_str(), 1);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 1;
}

}  // namespace thicken::app
