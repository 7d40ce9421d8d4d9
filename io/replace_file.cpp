#include "io/replace_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>

namespace thicken::io {

namespace {

std::error_code sync_path(const std::string& p, int flags) {
  const int fd = ::open(p.c_str(), flags | O_CLOEXEC);
  if (fd < 0) return {errno, std::generic_category()};
  std::error_code ec;
  // A folder's fsync may be refused (EINVAL) on file systems that order renames themselves.
  if (::fsync(fd) != 0 && !(errno == EINVAL && (flags & O_DIRECTORY))) ec = {errno, std::generic_category()};
  ::close(fd);
  return ec;
}

}  // namespace

std::error_code replace_file(const std::string& tmp, const std::string& path) {
  if (auto ec = sync_path(tmp, O_RDONLY)) return ec;
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) return ec;
  const auto full = std::filesystem::absolute(path, ec);
  if (ec) return ec;
  return sync_path(full.parent_path().string(), O_RDONLY | O_DIRECTORY);
}

}  // namespace thicken::io
