#include "io/toml_nesting.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "engine/errors.hpp"
#include "io/scene_keys.hpp"  // one_line: where may hold a --set text with its newlines

namespace thicken::io {

namespace {

// The end of the string that opens at text[i] (a quote), past its closing quote; newlines counted.
std::size_t skip_string(std::string_view text, std::size_t i, std::size_t& line) {
  const char q = text[i];
  const bool multi = text.substr(i, 3) == std::string_view(q == '"' ? "\"\"\"" : "'''");
  const std::string_view close = multi ? text.substr(i, 3) : text.substr(i, 1);
  for (std::size_t k = i + close.size(); k < text.size(); ++k) {
    if (text[k] == '\n') {
      ++line;
      if (!multi) return k;  // an unterminated one-line string: the parser says so
    }
    if (q == '"' && text[k] == '\\') {
      ++k;
      continue;
    }
    if (text.substr(k, close.size()) == close) return k + close.size();
  }
  return text.size();
}

}  // namespace

void check_toml_nesting(std::string_view text, const std::string& where) {
  std::vector<char> open;  // '[' an array, '{' an inline table, 'h' a table header
  bool in_key = true;      // reading a key: at the top level, in a header, or in an inline table
  std::size_t parts = 1, line = 1;
  auto deeper = [&](std::size_t depth) {
    if (depth > kMaxTomlNesting)
      throw InputError(
          one_line(fmt::format("{}:{}: nesting: a table header, dotted key, array or inline table nested "
                               "more than {} levels deep (thicken's files nest 3)",
                               where, line, kMaxTomlNesting)));
  };
  const auto top = [&] { return open.empty() ? '\0' : open.back(); };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '"' || c == '\'') {
      i = skip_string(text, i, line) - 1;
    } else if (c == '#') {
      while (i + 1 < text.size() && text[i + 1] != '\n') ++i;
    } else if (c == '\n') {
      ++line;
      if (open.empty() || top() == 'h') open.clear(), in_key = true, parts = 1;
    } else if (in_key) {
      if (c == '.') {
        deeper(open.size() + ++parts);
      } else if (c == '=') {
        in_key = false;
      } else if (c == '[' && open.empty()) {  // a header, [table] or [[array of tables]]
        open.push_back('h');
        if (i + 1 < text.size() && text[i + 1] == '[') ++i;
      } else if ((c == ']' && top() == 'h') || (c == '}' && top() == '{')) {
        open.pop_back(), in_key = false;
      }
    } else if (c == '[' || c == '{') {
      open.push_back(c);
      deeper(open.size());
      if (c == '{') in_key = true, parts = 1;
    } else if (c == ']' || c == '}') {
      if (!open.empty()) open.pop_back();
    } else if (c == ',' && top() == '{') {
      in_key = true, parts = 1;
    }
  }
}

void check_toml_file_nesting(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return;
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  check_toml_nesting(text.str(), path);
}

}  // namespace thicken::io
