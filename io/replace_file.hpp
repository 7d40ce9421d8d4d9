#pragma once
// Moving a finished temporary file over its destination so that a crash, even of the machine,
// leaves the old file or the new one whole, never a torn or empty one.
#include <string>
#include <system_error>

namespace thicken::io {

// Flushes `tmp` to the disk (fsync), renames it to `path`, then flushes the folder so that the
// rename itself is on the disk. An error (the temporary missing, a full disk, a failed rename)
// is returned for the caller to name; `tmp` is left in place then.
std::error_code replace_file(const std::string& tmp, const std::string& path);

}  // namespace thicken::io
