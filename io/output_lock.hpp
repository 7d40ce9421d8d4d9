#pragma once
// One output, one writer: `<output>.lock` holds the pid of the run writing `<output>`. A second run
// that targets it while that process lives is refused (InputError naming the holder); a lock left
// by a killed run (its pid gone) is taken over. Released when the OutputLock is destroyed.
#include <string>

namespace thicken::io {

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
