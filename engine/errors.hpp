#pragma once
// Error types that map to the exit codes of conventions.md: InputError -> 2, NumericalError -> 3,
// IoError (and anything else) -> 1.
#include <stdexcept>
#include <string>

namespace thicken {

// Bad input: a file, key or value the user must fix. The message is one line naming the file, key
// and reason; the CLI prints it and exits with code 2, before any output file is created.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A blow-up detected while running (NaN, runaway overlap, ...). The message names the step, strain,
// particles involved and the parameter to change; the CLI exits with code 3 after closing the output.
struct NumericalError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A file that was fine could not be written any more (disk full, file removed): not the user's
// input, so exit code 1. What was flushed before stays readable.
struct IoError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace thicken
