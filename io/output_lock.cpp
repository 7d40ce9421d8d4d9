#include "io/output_lock.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "engine/errors.hpp"

namespace thicken::io {

bool process_alive(long pid) {
  if (pid <= 0 || (::kill(static_cast<pid_t>(pid), 0) != 0 && errno != EPERM)) return false;
  std::ifstream stat(fmt::format("/proc/{}/stat", pid));
  std::string line;
  std::getline(stat, line);
  const auto close = line.rfind(')');
  return close == std::string::npos || close + 2 >= line.size() || (line[close + 2] != 'Z' && line[close + 2] != 'X');
}

std::pair<std::uint64_t, std::uint64_t> file_identity(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return {0, 0};
  return {static_cast<std::uint64_t>(st.st_dev), static_cast<std::uint64_t>(st.st_ino)};
}

OutputLock::OutputLock(const std::string& output, const std::string& command) : path_(output + ".lock") {
  // A lock thicken left is a regular file: a folder or a link of that name is someone else's, which
  // taking a stale lock over would remove.
  struct stat st {};
  if (::lstat(path_.c_str(), &st) == 0 && !S_ISREG(st.st_mode))
    throw InputError(
        fmt::format("{}: the output lock {} is not a regular file (a folder or a link); thicken "
                    "writes its own there: move it away",
                    output, path_));
  for (int attempt = 0; attempt < 3; ++attempt) {
    const int fd = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0644);
    if (fd >= 0) {
      const std::string pid = std::to_string(::getpid()) + "\n" + command + "\n";
      const ssize_t n = ::write(fd, pid.data(), pid.size());
      ::close(fd);
      if (n != static_cast<ssize_t>(pid.size()))
        throw InputError(fmt::format("{}: cannot write the output lock", path_));
      return;
    }
    if (errno != EEXIST)
      throw InputError(
          fmt::format("{}: cannot create the output lock: {} (is the folder writable?)", output, std::strerror(errno)));
    long holder = 0;
    std::string what;
    std::ifstream(path_) >> holder >> what;
    if (holder > 0 && holder != ::getpid() && process_alive(holder))
      throw InputError(
          fmt::format("{}: another {} (process {}) is writing this output; wait for it, or choose "
                      "another -o (lock {})",
                      output, what.empty() || what == "run" ? "run" : "thicken " + what, holder, path_));
    std::error_code ec;
    std::filesystem::remove(path_, ec);  // stale: its run is gone
  }
  throw InputError(fmt::format("{}: cannot take the output lock", path_));
}

OutputLock::~OutputLock() {
  std::error_code ec;
  std::filesystem::remove(path_, ec);
}

}  // namespace thicken::io
