#pragma once
// Line-by-line reading of text inputs (LAMMPS data and dump files) that knows its line number, so
// that every parse error can say `file:line: reason` (conventions.md, exit code 2).
#include <cstdint>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

namespace thicken::io {

class LineReader {
 public:
  explicit LineReader(const std::string& path);  // InputError when the file cannot be opened

  // The next line (without the newline); false at end of file.
  bool next(std::string& line);
  std::size_t line_no() const { return line_no_; }  // of the last line returned
  const std::string& path() const { return path_; }

  // Throws InputError "path:line: reason" for the last line returned.
  [[noreturn]] void fail(const std::string& reason) const;
  // Throws InputError "path:line: reason" for the line after the last one (unexpected end of file).
  [[noreturn]] void fail_eof(const std::string& reason) const;

  double to_double(std::string_view token, std::string_view what) const;
  std::int64_t to_int(std::string_view token, std::string_view what) const;

 private:
  std::string path_;
  std::ifstream in_;
  std::size_t line_no_ = 0;
};

// Whitespace-separated tokens; views into `line`.
std::vector<std::string_view> split_ws(std::string_view line);
void split_ws(std::string_view line, std::vector<std::string_view>& out);
// The line without a trailing '#' comment.
std::string_view strip_comment(std::string_view line);

}  // namespace thicken::io
