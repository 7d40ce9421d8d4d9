// The engine's hot loops, marked "// vectorised" on their `for` line, are vectorised in this build:
// GCC's report of the loops it vectorised (written by the normal compile, engine/CMakeLists.txt)
// names each of those lines. A loop that stops vectorising (an alias the compiler cannot rule out,
// a call it cannot inline) runs several times slower, and no other test would notice.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <set>
#include <string>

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
