// The engine's hot loops, marked "// vectorised" on their `for` line, are vectorised in this build:
// GCC's report of the loops it vectorised (rewritten by each compile of the file, engine/CMakeLists.txt
// and cmake/vectoriser_report.sh) names each of those lines. A loop that stops vectorising (an alias
// the compiler cannot rule out, a call it cannot inline) runs several times slower, and no other test
// would notice.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <set>
#include <string>

#include "tests/shell.hpp"

namespace {

// Lines of the source that carry the marker.
std::set<int> marked_lines(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in) << "cannot read " << path;
  std::set<int> out;
  std::string line;
  for (int k = 1; std::getline(in, line); ++k)
    if (line.find("// vectorised") != std::string::npos) out.insert(k);
  return out;
}

// Lines of `file` that the report says hold a vectorised loop (any instantiation).
std::set<int> vectorised_lines(const std::string& report, const std::string& file) {
  std::ifstream in(report);
  EXPECT_TRUE(in) << "no vectoriser report " << report << " (built by engine/CMakeLists.txt with GCC)";
  const std::regex entry(".*" + file + ":([0-9]+):[0-9]+: optimized: loop vectorized.*");
  std::set<int> out;
  std::string line;
  std::smatch m;
  while (std::getline(in, line))
    if (std::regex_match(line, m, entry)) out.insert(std::stoi(m[1]));
  return out;
}

}  // namespace

TEST(Vectoriser, MarkedLoopsOfTheEngineAreVectorised) {
#if !defined(__GNUC__) || defined(__clang__)
  GTEST_SKIP() << "the report is GCC's (-fopt-info-vec-optimized)";
#endif
  for (const std::string name : {"pair_forces", "integrator"}) {
    const std::string source = std::string(THICKEN_SOURCE_DIR) + "/engine/" + name + ".cpp";
    const std::string report = std::string(THICKEN_BINARY_DIR) + "/vectoriser/" + name + ".txt";
    const std::set<int> marked = marked_lines(source);
    EXPECT_FALSE(marked.empty()) << source << " marks no loop";
    const std::set<int> done = vectorised_lines(report, "engine/" + name + ".cpp");
    for (int line : marked)
      EXPECT_TRUE(done.count(line)) << source << ":" << line << " is marked vectorised, but " << report
                                    << " has no vectorised loop on that line";
  }
}

namespace {

std::string read_all(const std::filesystem::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// `sh cmake/vectoriser_report.sh <compiler> -c <source> -fopt-info-vec-optimized=<report> <flags>`:
// its exit code, and what it printed.
thicken::testing::Result compile_with_report(const std::filesystem::path& source, const std::filesystem::path& report,
                                             const std::string& flags) {
  return thicken::testing::shell("sh " + std::string(THICKEN_SOURCE_DIR) + "/cmake/vectoriser_report.sh " +
                                 THICKEN_CXX_COMPILER + " -c " + source.string() + " -o " + source.string() +
                                 ".o -fopt-info-vec-optimized=" + report.string() + " " + flags + " 2>&1");
}

}  // namespace

// The report is this compile's alone: GCC's own file would gain a line per compile, and keep a loop
// that no longer vectorises.
TEST(Vectoriser, EachCompileRewritesItsReport) {
#if !defined(__GNUC__) || defined(__clang__)
  GTEST_SKIP() << "the report is GCC's (-fopt-info-vec-optimized)";
#endif
  const auto dir =
      std::filesystem::temp_directory_path() /
      ("thicken-test-vectoriser-" + std::to_string(std::hash<std::string>{}(THICKEN_BINARY_DIR) % 0x10000));
  std::filesystem::create_directories(dir);
  const auto source = dir / "loop.cpp", report = dir / "loop.txt";
  std::ofstream(source) << "void add(double* __restrict a, const double* __restrict b, int n) {\n"
                           "  for (int i = 0; i < n; ++i) a[i] += 2 * b[i];\n"
                           "}\n"
                           "int unused_here() { int x; return 0; }\n";
  for (int compile = 0; compile < 2; ++compile) {
    const auto r = compile_with_report(source, report, "-O3 -Wall");
    ASSERT_EQ(r.code, 0) << r.out;
    EXPECT_NE(r.out.find("unused variable"), std::string::npos) << "warnings pass through:\n" << r.out;
    EXPECT_EQ(r.out.find("optimized:"), std::string::npos) << "the report's lines stay out of the log:\n" << r.out;
    const std::string text = read_all(report);
    EXPECT_EQ(vectorised_lines(report.string(), "loop.cpp"), std::set<int>{2}) << text;
    EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1) << "compile " << compile << ":\n" << text;
  }
  // The same loop unvectorised (-O1): the old line is gone.
  const auto o1 = compile_with_report(source, report, "-O1");
  ASSERT_EQ(o1.code, 0) << o1.out;
  EXPECT_TRUE(vectorised_lines(report.string(), "loop.cpp").empty()) << read_all(report);
  // A failed compile keeps its exit code and its error, and leaves no report line either.
  std::ofstream(source, std::ios::app) << "int broken( {\n";
  const auto failed = compile_with_report(source, report, "-O3");
  EXPECT_NE(failed.code, 0) << failed.out;
  EXPECT_NE(failed.out.find("error"), std::string::npos) << failed.out;
  EXPECT_TRUE(vectorised_lines(report.string(), "loop.cpp").empty()) << read_all(report);
  std::filesystem::remove_all(dir);
}
