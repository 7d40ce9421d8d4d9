// Inputs the libFuzzer targets (tests/fuzz, docs/fuzzing.md) found a reader mishandling: each is
// now refused with one InputError line that says why. The damaged HDF5 files and dumps are in
// tests/io/data/fuzz/, as the fuzzer wrote them (or shortened by hand to the same fault).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "engine/errors.hpp"
#include "io/checkpoint.hpp"
#include "io/lammps_data.hpp"
#include "io/lammps_dump.hpp"
#include "io/scene.hpp"
#include "io/trajectory.hpp"

namespace fs = std::filesystem;
using thicken::InputError;

namespace {

std::string data(const std::string& name) { return std::string(THICKEN_SOURCE_DIR) + "/tests/io/data/fuzz/" + name; }

// The message of the InputError that f throws; fails the test if f throws nothing or another type.
template <class F>
std::string input_error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError";
  return "";
}

void expect_one_line_naming(const std::string& message, const std::string& reason) {
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  EXPECT_NE(message.find(reason), std::string::npos) << message;
}

}  // namespace

// A newline in a --set text or in a scene's string value used to split the error over two lines.
TEST(FuzzRegression, ControlCharactersInSceneInputStayOnOneLine) {
  expect_one_line_naming(input_error_of([] { thicken::io::load_scene("", {"output.fil\n[system]=1"}); }),
                         "--set output.fil\\x0a[system]=1");
  expect_one_line_naming(input_error_of([] { thicken::io::load_scene("", {"integrator.type=\"a\\nb\""}); }),
                         "\"a\\x0ab\" is not one of");
}

// A --set text with a newline and a value nested too deep for toml++ used to echo the newline in
// the nesting refusal (found by fuzz_scene; tests/fuzz/corpus/scene/set-newline-nesting.toml).
TEST(FuzzRegression, ATooDeepSetValueWithANewlineStaysOnOneLine) {
  expect_one_line_naming(
      input_error_of([] { thicken::io::load_scene("", {"system.N=" + std::string(70, '[') + "\nx"}); }),
      "nested more than");
}

// L = 1e10 at the default phi used to give llround(1e30 particles), a negative N.
// A --set string of invalid UTF-8 used to be accepted, then written into a resolved scene that
// TOML could not read again.
TEST(FuzzRegression, ASetValueOfInvalidUtf8IsRefused) {
  expect_one_line_naming(input_error_of([] { thicken::io::load_scene("", {"output.file=a\xff.h5"}); }),
                         "not valid UTF-8");
}

TEST(FuzzRegression, ABoxTooLargeForTheEngineIsRefused) {
  expect_one_line_naming(input_error_of([] {
                           thicken::io::load_scene("", {"system.L=1e10", "system.N=0"});
                         }),
                         "more than 2^31");
}

// Decreasing pair offsets (a flipped bit in /checkpoint/pairs/row) used to load, and the engine
// would index pairs out of bounds.
TEST(FuzzRegression, ACheckpointWithACorruptPairListIsRefused) {
  expect_one_line_naming(input_error_of([] { thicken::io::read_checkpoint(data("checkpoint-decreasing-row.h5")); }),
                         "/checkpoint: pair offsets decrease");
}

// A frame with a box edge that is not positive and finite used to reach the analyses.
TEST(FuzzRegression, ATrajectoryFrameWithABadBoxIsRefused) {
  expect_one_line_naming(input_error_of([] { thicken::io::read_trajectory(data("trajectory-bad-edge.h5")); }),
                         "is not a positive number");
}

// NUMBER OF ATOMS 1e11 used to allocate 3.2 TB before reading the first atom line.
TEST(FuzzRegression, ADumpAtomCountIsNotTrustedForMemory) {
  expect_one_line_naming(input_error_of([] { thicken::io::read_dump(data("huge-atom-count.dump")); }),
                         "promises 100000000000 atom lines, found 1");
}

// from_chars reads "nan" and "inf": an infinite box edge and a NaN position used to be accepted.
TEST(FuzzRegression, NanAndInfInTextFilesAreRefused) {
  expect_one_line_naming(input_error_of([] { thicken::io::read_dump(data("nan-and-inf.dump")); }),
                         ":6: 'inf' is not a finite number (xhi)");
  const fs::path p = fs::path(THICKEN_BINARY_DIR) / "test-scratch" / "fuzz-nan.data";
  fs::create_directories(p.parent_path());
  std::ofstream(p)
      << "title\n\n1 atoms\n0 2 xlo xhi\n0 2 ylo yhi\n0 2 zlo zhi\n\nAtoms # sphere\n\n1 1 1 1 nan 0.5 0.5\n";
  expect_one_line_naming(input_error_of([&] { thicken::io::read_lammps_data(p.string()); }),
                         ":10: 'nan' is not a finite number (x)");
}
