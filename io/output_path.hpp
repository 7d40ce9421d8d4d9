#pragma once
// Checks of an output path before anything is written (conventions.md: bad input is refused before
// any output exists), so that a missing or unwritable folder gets one clear line rather than HDF5's
// raw error stack, and an output that names an input cannot overwrite it.
#include <string>
#include <vector>

namespace thicken::io {

// InputError "<option> <path>: <reason>" unless `path` can be created: its folder exists, is a
// folder and is writable, and `path` itself is not a folder. `option` is how the user gave the path
// ("-o", "output.file").
void check_output_path(const std::string& path, const std::string& option);

// InputError when `output` is the same file as one of `inputs` (which would be overwritten).
void check_not_an_input(const std::string& output, const std::string& option, const std::vector<std::string>& inputs);

// MemAvailable from /proc/meminfo in bytes, or 0 when unknown (then memory checks are skipped).
double mem_available();

}  // namespace thicken::io
