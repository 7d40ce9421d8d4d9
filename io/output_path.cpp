#include "io/output_path.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "engine/errors.hpp"
#include "io/message_text.hpp"
#include "io/scene_keys.hpp"

namespace thicken::io {

namespace fs = std::filesystem;

namespace {
constexpr std::size_t kNameMax = 255, kPathMax = 4095;  // NAME_MAX and PATH_MAX - 1 of Linux
}

int control_character(std::string_view name) {
  for (const char c : name)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) return static_cast<unsigned char>(c);
  return -1;
}

void check_path_text(const std::string& path, const std::string& option) {
  if (const int c = control_character(path); c >= 0)
    throw InputError(fmt::format("{} {}: the name holds the control character \\x{:02x} {}", option,
                                 one_line(clip(path)), c, kControlCharacterReason));
}

void check_output_path(const std::string& path, const std::string& option) {
  check_path_text(path, option);
  const std::string where = fmt::format("{} {}", option, path);
  if (path.empty()) throw InputError(fmt::format("{}: empty output path", option));
  if (path.size() > kPathMax)
    throw InputError(
        fmt::format("{} {}: the path is {} bytes long, more than {}", option, clip(path), path.size(), kPathMax));
  for (const auto& part : fs::path(path))
    if (part.native().size() > kNameMax)
      throw InputError(fmt::format("{} {}: the name '{}' is {} bytes long, more than {}", option, clip(path),
                                   clip(part.native()), part.native().size(), kNameMax));
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw InputError(fmt::format("{}: is a folder; give a file name inside it", where));
  if (fs::exists(path, ec) && !fs::is_regular_file(path, ec))
    throw InputError(
        fmt::format("{}: is not a regular file (a device, pipe or socket); thicken writes files it can "
                    "replace, give a file name",
                    where));
  fs::path folder = fs::path(path).parent_path();
  if (folder.empty()) folder = ".";
  if (!fs::exists(folder, ec))
    throw InputError(fmt::format("{}: the folder '{}' does not exist (create it first)", where, folder.string()));
  if (!fs::is_directory(folder, ec)) throw InputError(fmt::format("{}: '{}' is not a folder", where, folder.string()));
  if (::access(folder.c_str(), W_OK | X_OK) != 0)
    throw InputError(
        fmt::format("{}: the folder '{}' is not writable ({})", where, folder.string(), std::strerror(errno)));
  if (fs::exists(path, ec) && ::access(path.c_str(), W_OK) != 0)
    throw InputError(fmt::format("{}: the file exists and is not writable ({})", where, std::strerror(errno)));
}

void check_regular_input(const std::string& path, const std::string& what) {
  std::error_code ec;
  if (fs::exists(path, ec) && !fs::is_directory(path, ec) && !fs::is_regular_file(path, ec))
    throw InputError(
        fmt::format("{}: {} is not a regular file (a device or a pipe, which never ends or blocks)", path, what));
}

void check_not_an_input(const std::string& output, const std::string& option, const std::vector<std::string>& inputs) {
  std::error_code ec;
  if (!fs::exists(output, ec)) return;
  for (const auto& in : inputs)
    if (!in.empty() && fs::equivalent(output, in, ec))
      throw InputError(
          fmt::format("{} {}: is also an input ({}); writing it would destroy that input, choose "
                      "another output",
                      option, output, in));
}

double mem_available() {
  std::ifstream in("/proc/meminfo");
  std::string name, unit;
  double kb = 0;
  while (in >> name >> kb) {
    std::getline(in, unit);
    if (name == "MemAvailable:") return kb * 1024.0;
  }
  return 0.0;
}

}  // namespace thicken::io
