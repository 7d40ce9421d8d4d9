#include "io/message_text.hpp"

#include "io/scene_keys.hpp"

namespace thicken::io {

namespace {

// The largest cut <= at that does not split a UTF-8 character.
std::size_t boundary(std::string_view text, std::size_t at) {
  while (at > 0 && at < text.size() && (static_cast<unsigned char>(text[at]) & 0xc0) == 0x80) --at;
  return at;
}

}  // namespace

std::string clip(std::string_view text, std::size_t max) {
  if (text.size() <= max) return std::string(text);
  return std::string(text.substr(0, boundary(text, max))) + "...";
}

std::string short_message(std::string_view text) {
  const std::string message = one_line(text);  // one line, whatever a value held
  std::string out;
  for (std::size_t i = 0; i < message.size();) {
    const std::size_t space = message.find(' ', i);
    const std::size_t end = space == std::string::npos ? message.size() : space;
    const std::string_view word = std::string_view(message).substr(i, end - i);
    out += clip(word, kMaxWord);
    if (word.size() > kMaxWord && word.back() == ':') out += ':';  // "<file>: <key>: <reason>" stays apart
    if (end < message.size()) out += ' ';
    i = end + 1;
  }
  if (out.size() <= kMaxMessage) return out;
  const std::size_t head = boundary(out, kMaxMessage / 2);
  const std::size_t tail = boundary(out, out.size() - kMaxMessage / 4);
  return out.substr(0, head) + " ... " + out.substr(tail);
}

}  // namespace thicken::io
