#pragma once
// A cheap scan of TOML text for how deeply it nests, before toml++ parses it: toml++ builds (and
// frees) a table per component of a table header or dotted key recursively, so a header nested
// tens of thousands of levels deep overflows the stack (SIGSEGV) instead of failing. thicken's
// files nest 3 levels at most; anything deeper than kMaxTomlNesting is refused with one line.
#include <cstddef>
#include <string>
#include <string_view>

namespace thicken::io {

inline constexpr std::size_t kMaxTomlNesting = 64;

// InputError "<where>:<line>: nesting: ..." when a key path (table header, dotted key) together
// with the arrays and inline tables around it is more than kMaxTomlNesting levels deep.
void check_toml_nesting(std::string_view text, const std::string& where);

// The same for a file (nothing when it cannot be read: its reader says why).
void check_toml_file_nesting(const std::string& path);

}  // namespace thicken::io
