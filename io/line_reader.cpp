#include "io/line_reader.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <cstring>

#include "engine/errors.hpp"
#include "io/output_path.hpp"

namespace thicken::io {

LineReader::LineReader(const std::string& path) : path_(path) {
  check_regular_input(path, "the file");  // before opening: a pipe would block the open itself
  in_.open(path, std::ios::binary);
  if (!in_) throw InputError(fmt::format("{}: cannot open for reading ({})", path, std::strerror(errno)));
}

bool LineReader::next(std::string& line) {
  if (!std::getline(in_, line)) return false;
  if (!line.empty() && line.back() == '\r') line.pop_back();  // files written on Windows
  ++line_no_;
  return true;
}

void LineReader::fail(const std::string& reason) const {
  throw InputError(fmt::format("{}:{}: {}", path_, line_no_, reason));
}

void LineReader::fail_eof(const std::string& reason) const {
  throw InputError(fmt::format("{}:{}: unexpected end of file: {}", path_, line_no_ + 1, reason));
}

double LineReader::to_double(std::string_view t, std::string_view what) const {
  double v = 0;
  // from_chars does not take a leading '+', which some writers emit.
  const char* b = t.data() + (!t.empty() && t[0] == '+' ? 1 : 0);
  const auto [p, ec] = std::from_chars(b, t.data() + t.size(), v);
  if (ec != std::errc() || p != t.data() + t.size()) fail(fmt::format("cannot read '{}' as a number ({})", t, what));
  // from_chars reads "nan" and "inf": no box, position or velocity of these files may be either.
  if (!std::isfinite(v)) fail(fmt::format("'{}' is not a finite number ({})", t, what));
  return v;
}

std::int64_t LineReader::to_int(std::string_view t, std::string_view what) const {
  std::int64_t v = 0;
  const char* b = t.data() + (!t.empty() && t[0] == '+' ? 1 : 0);
  const auto [p, ec] = std::from_chars(b, t.data() + t.size(), v);
  if (ec != std::errc() || p != t.data() + t.size()) fail(fmt::format("cannot read '{}' as an integer ({})", t, what));
  return v;
}

void split_ws(std::string_view line, std::vector<std::string_view>& out) {
  out.clear();
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    const std::size_t b = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
    if (i > b) out.push_back(line.substr(b, i - b));
  }
}

std::vector<std::string_view> split_ws(std::string_view line) {
  std::vector<std::string_view> out;
  split_ws(line, out);
  return out;
}

std::string_view strip_comment(std::string_view line) {
  const auto h = line.find('#');
  return h == std::string_view::npos ? line : line.substr(0, h);
}

}  // namespace thicken::io
