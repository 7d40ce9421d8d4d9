#pragma once
// One output, one writer: `<output>.lock` holds the pid of the command writing `<output>` and its
// name. Every command that writes a file takes it (run for its output, its checkpoint and the
// checkpoint's temporary, analyze,
// pack, export, sweep for its table, fss), so a second one that targets the file while that process
// lives is refused (InputError naming the holder); a lock left by a killed one (its pid gone) is
// taken over. Released when the OutputLock is destroyed.
#include <cstdint>
#include <string>
#include <utility>

namespace thicken::io {

// A live process: it exists and is no zombie (a killed run or sweep point may wait unreaped where no
// init reaps it, e.g. in a container). The output lock and the sweep's point markers use it.
bool process_alive(long pid);

// The file's device and inode ({0, 0} when it is missing): a run compares them at its end, so that
// an output another program removed or replaced meanwhile is an error, not a success.
std::pair<std::uint64_t, std::uint64_t> file_identity(const std::string& path);

class OutputLock {
 public:
  // `command`: what holds it, for the message a second writer gets ("run", "analyze", ...).
  explicit OutputLock(const std::string& output, const std::string& command = "run");
  ~OutputLock();
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;

 private:
  std::string path_;
};

}  // namespace thicken::io
