// replace_file: the temporary takes the destination's place whole, or an error leaves both as
// they were.
#include "io/replace_file.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace fs = std::filesystem;
using thicken::io::replace_file;

namespace {

fs::path fresh_folder(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("thicken_replace_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

std::string read(const fs::path& p) {
  std::ostringstream s;
  s << std::ifstream(p).rdbuf();
  return s.str();
}

}  // namespace

TEST(ReplaceFile, TheTemporaryReplacesTheOldFileWhole) {
  const auto d = fresh_folder("ok");
  write(d / "table.csv", "old\n");
  write(d / "table.csv.tmp", "new, and longer\n");
  EXPECT_FALSE(replace_file((d / "table.csv.tmp").string(), (d / "table.csv").string()));
  EXPECT_EQ(read(d / "table.csv"), "new, and longer\n");
  EXPECT_FALSE(fs::exists(d / "table.csv.tmp"));
  // A relative destination: its folder is the working directory's.
  const auto cwd = fs::current_path();
  fs::current_path(d);
  write("a.tmp", "x");
  EXPECT_FALSE(replace_file("a.tmp", "a"));
  EXPECT_EQ(read("a"), "x");
  fs::current_path(cwd);
  fs::remove_all(d);
}

TEST(ReplaceFile, AMissingTemporaryIsAnErrorAndTheOldFileStays) {
  const auto d = fresh_folder("missing");
  write(d / "checkpoint", "kept");
  const auto ec = replace_file((d / "checkpoint.tmp").string(), (d / "checkpoint").string());
  EXPECT_EQ(ec, std::errc::no_such_file_or_directory);
  EXPECT_EQ(read(d / "checkpoint"), "kept");
  fs::remove_all(d);
}

TEST(ReplaceFile, AFailedRenameLeavesTheTemporary) {
  const auto d = fresh_folder("rename");
  write(d / "data.tmp", "new");
  fs::create_directories(d / "data" / "inside");  // a non-empty folder cannot be replaced by a file
  EXPECT_TRUE(replace_file((d / "data.tmp").string(), (d / "data").string()));
  EXPECT_EQ(read(d / "data.tmp"), "new");
  fs::remove_all(d);
}
