#pragma once
// The version and git revision recorded in every output file (/parameters).
namespace thicken::io {
const char* thicken_version();
const char* git_revision();
}  // namespace thicken::io
