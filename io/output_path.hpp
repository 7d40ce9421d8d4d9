#pragma once
// Checks of an output path before anything is written (conventions.md: bad input is refused before
// any output exists), so that a missing or unwritable folder gets one clear line rather than HDF5's
// raw error stack, and an output that names an input cannot overwrite it.
#include <string>
#include <string_view>
#include <vector>

namespace thicken::io {

// InputError "<option> <path>: <reason>" unless `path` can be created: a name the system takes as
// it is (check_path_text, no component over 255 bytes), its folder exists, is a folder and is
// writable, and `path` itself is not a folder, a device or a pipe (thicken replaces the files it
// writes). `option` is how the user gave the path ("-o", "output.file").
void check_output_path(const std::string& path, const std::string& option);

// InputError "<option> <path>: <reason>" when a path holds a NUL byte or another control character:
// the system would cut the name at the NUL and read or write (and remove) another file.
void check_path_text(const std::string& path, const std::string& option);
// The first control character of a name (its code), or -1: what check_path_text refuses.
int control_character(std::string_view name);
inline constexpr const char* kControlCharacterReason =
    "(a NUL byte ends a file name early, so another file would be used): give a plain name";

// InputError "<path>: <what> is not a regular file ..." when `path` exists but is a device or a pipe:
// reading /dev/zero never ends, a pipe blocks. A missing file is left to its reader to name.
void check_regular_input(const std::string& path, const std::string& what);

// InputError when `output` is the same file as one of `inputs` (which would be overwritten).
void check_not_an_input(const std::string& output, const std::string& option, const std::vector<std::string>& inputs);

// MemAvailable from /proc/meminfo in bytes, or 0 when unknown (then memory checks are skipped).
double mem_available();

}  // namespace thicken::io
