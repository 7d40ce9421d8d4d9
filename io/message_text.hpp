#pragma once
// Keeping error lines short: a 1 MB key or value in a file must not become a 1 MB message.
#include <cstddef>
#include <string>
#include <string_view>

namespace thicken::io {

// What a message echoes of the user's text (a key, a value): at most `max` bytes, cut at a UTF-8
// character boundary and marked with "..." when cut.
std::string clip(std::string_view text, std::size_t max = 80);

// The last guard before a message is printed: control characters written as \xNN, every run of more than kMaxWord bytes
// without a space is clipped, and a message still longer than kMaxMessage keeps its start (the file and key) and its
// end (the reason) around a "...".
inline constexpr std::size_t kMaxWord = 256, kMaxMessage = 1024;
std::string short_message(std::string_view message);

}  // namespace thicken::io
