// LAMMPS data files (atom_style sphere): the peer's packing, and malformed files naming their line.
#include "io/lammps_data.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "engine/errors.hpp"

namespace fs = std::filesystem;
using thicken::InputError;
using thicken::io::read_lammps_data;

namespace {

std::string peer_data() { return fs::path(THICKEN_SOURCE_DIR) / "scenes/peer/packed-1688.data"; }

std::string scratch(const std::string& name, const std::string& text) {
  const fs::path dir = fs::path(THICKEN_BINARY_DIR) / "test-scratch" / "lammps_data";
  fs::create_directories(dir);
  std::ofstream(dir / name) << text;
  return (dir / name).string();
}

std::string error_of(const std::string& text) {
  const std::string p = scratch("bad.data", text);
  try {
    read_lammps_data(p);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError for:\n" << text;
  return "";
}

const char* kSmall = R"(LAMMPS data file, three atoms

3 atoms
1 atom types

0 4.0 xlo xhi
-1 3.0 ylo yhi
0 4.0 zlo zhi
0 0.5 0 xy xz yz

Masses

1 1.0

Atoms # sphere

3 1 1.0 1.909859 3.0 3.0 3.0 0 0 1
1 1 1.2 1.909859 1.0 1.0 1.0 0 0 0
2 1 1.0 1.909859 2.0 2.0 2.0 1 -1 0

Velocities

2 0.2 0 0 0 0 0
1 0.1 0 0 0 0.5 0
3 0.3 0 0 0 0 0
)";

}  // namespace

TEST(LammpsData, PeerPacking) {
  const auto d = read_lammps_data(peer_data());
  ASSERT_EQ(d.natoms, 1688);
  ASSERT_EQ(d.size(), 1688u);
  for (int a = 0; a < 3; ++a) {
    EXPECT_DOUBLE_EQ(d.lo[a], 0.0);
    EXPECT_DOUBLE_EQ(d.hi[a], 11.64);
  }
  EXPECT_TRUE(d.triclinic);
  EXPECT_EQ(d.xz, 0.0);
  EXPECT_TRUE(d.has_velocities);
  EXPECT_TRUE(std::is_sorted(d.id.begin(), d.id.end()));
  EXPECT_EQ(d.id.front(), 1);
  EXPECT_EQ(d.id.back(), 1688);
  // The first atom line of the file is id 1.
  EXPECT_DOUBLE_EQ(d.x[0], 4.568510060008759);
  EXPECT_DOUBLE_EQ(d.z[0], 5.396195693102207);
  for (std::size_t i = 0; i < d.size(); ++i) ASSERT_EQ(d.diameter[i], 1.0);

  // README: minimum centre distance 1.000005 d (periodic minimum image, brute force).
  const double L = 11.64;
  double min_r2 = 1e300;
  for (std::size_t i = 0; i < d.size(); ++i)
    for (std::size_t j = i + 1; j < d.size(); ++j) {
      double dx = d.x[i] - d.x[j], dy = d.y[i] - d.y[j], dz = d.z[i] - d.z[j];
      dx -= L * std::round(dx / L), dy -= L * std::round(dy / L), dz -= L * std::round(dz / L);
      min_r2 = std::min(min_r2, dx * dx + dy * dy + dz * dz);
    }
  EXPECT_NEAR(std::sqrt(min_r2), 1.000005, 1e-6);
}

TEST(LammpsData, HeaderOnly) {
  const auto h = thicken::io::read_lammps_data_header(peer_data());
  EXPECT_EQ(h.natoms, 1688);
  EXPECT_DOUBLE_EQ(h.length(2), 11.64);
  EXPECT_EQ(h.size(), 0u);
}

TEST(LammpsData, SortsByIdAndMapsVelocities) {
  const auto d = read_lammps_data(scratch("small.data", kSmall));
  ASSERT_EQ(d.size(), 3u);
  EXPECT_EQ(d.id, (std::vector<std::int64_t>{1, 2, 3}));
  EXPECT_DOUBLE_EQ(d.diameter[0], 1.2);
  EXPECT_DOUBLE_EQ(d.x[1], 2.0);
  EXPECT_EQ(d.ix[1], 1);
  EXPECT_EQ(d.iy[1], -1);
  EXPECT_EQ(d.iz[2], 1);
  EXPECT_DOUBLE_EQ(d.lo[1], -1.0);
  EXPECT_DOUBLE_EQ(d.length(1), 4.0);
  EXPECT_DOUBLE_EQ(d.xz, 0.5);
  ASSERT_TRUE(d.has_velocities);
  EXPECT_DOUBLE_EQ(d.vx[0], 0.1);
  EXPECT_DOUBLE_EQ(d.vx[1], 0.2);
  EXPECT_DOUBLE_EQ(d.vx[2], 0.3);
  EXPECT_DOUBLE_EQ(d.wy[0], 0.5);
}

TEST(LammpsData, MalformedFilesNameTheLine) {
  std::string s = kSmall;
  // Line numbers count from 1; the atom with id 1 is on line 18.
  std::string bad = s;
  bad.replace(bad.find("1 1 1.2 1.909859 1.0 1.0 1.0"), 28, "1 1 1.2 1.909859 1.0 abc 1.0");
  std::string m = error_of(bad);
  EXPECT_NE(m.find("bad.data:18: cannot read 'abc' as a number (y)"), std::string::npos) << m;

  bad = s;
  bad.replace(bad.find("3 atoms"), 7, "4 atoms");
  m = error_of(bad);
  EXPECT_NE(m.find("bad.data:15: the Atoms section has 3 lines but the header says 4 atoms"), std::string::npos) << m;

  bad = s;
  bad.replace(bad.find("Atoms # sphere"), 14, "Atoms # atomic");
  m = error_of(bad);
  EXPECT_NE(m.find("atom_style 'atomic'"), std::string::npos) << m;

  bad = s;
  bad.replace(bad.find("2 0.2 0 0 0 0 0"), 15, "7 0.2 0 0 0 0 0");
  m = error_of(bad);
  EXPECT_NE(m.find("bad.data:23: velocity for atom id 7"), std::string::npos) << m;

  m = error_of(s.substr(0, s.find("Atoms # sphere")));
  EXPECT_NE(m.find("no Atoms section"), std::string::npos) << m;

  m = error_of("title\n\n3 atoms\n0 1 xlo xhi\n0 1 ylo yhi\n\nAtoms\n\n");
  EXPECT_NE(m.find("no 'zlo zhi' line"), std::string::npos) << m;

  try {
    read_lammps_data("/nonexistent/file.data");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/file.data: cannot open"), std::string::npos);
  }
}
