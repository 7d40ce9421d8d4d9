#pragma once
// One output, one writer: `<output>.lock` holds the pid of the run writing `<output>`. A second run
// that targets it while that process lives is refused (InputError naming the holder); a lock left
// by a killed run (its pid gone) is taken over. Released when the OutputLock is destroyed.
#include <string>

namespace thicken::io {

// A live process: it exists and is no zombie (a killed run or sweep point may wait unreaped where no
// init reaps it, e.g. in a container). The output lock and the sweep's point markers use it.
bool process_alive(long pid);

class OutputLock {
 public:
  explicit OutputLock(const std::string& output);
  ~OutputLock();
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;

 private:
  std::string path_;
};

}  // namespace thicken::io
