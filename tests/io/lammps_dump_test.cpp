// LAMMPS dumps: orthogonal and triclinic (xz tilt = Lees-Edwards offset) boxes, scaled coordinates,
// frames written by Debian's LAMMPS, the writer round trip, and malformed files naming their line.
#include "io/lammps_dump.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>

#include "engine/errors.hpp"
#include "io/lammps_data.hpp"

namespace fs = std::filesystem;
using thicken::InputError;
using thicken::io::DumpFrame;
using thicken::io::read_dump;

namespace {

fs::path data_dir() { return fs::path(THICKEN_SOURCE_DIR) / "tests" / "io" / "data"; }

std::string scratch(const std::string& name, const std::string& text) {
  const fs::path dir = fs::path(THICKEN_BINARY_DIR) / "test-scratch" / "lammps_dump";
  fs::create_directories(dir);
  std::ofstream(dir / name) << text;
  return (dir / name).string();
}

std::string error_of(const std::string& text) {
  const std::string p = scratch("bad.dump", text);
  try {
    read_dump(p);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError for:\n" << text;
  return "";
}

// Distance between two points of the same LE-periodic box (minimum image, offset applied).
double le_distance(const thicken::analysis::Snapshot& s, double x1, double y1, double z1, double x2, double y2,
                   double z2) {
  double dx = x1 - x2, dy = y1 - y2, dz = z1 - z2;
  const double nz = std::round(dz / s.L[2]);
  dz -= nz * s.L[2];
  dx -= nz * s.le_offset;
  dx -= s.L[0] * std::round(dx / s.L[0]);
  dy -= s.L[1] * std::round(dy / s.L[1]);
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

void expect_wrapped(const thicken::analysis::Snapshot& s) {
  for (std::size_t i = 0; i < s.size(); ++i) {
    EXPECT_GE(s.x[i], 0.0);
    EXPECT_LT(s.x[i], s.L[0]);
    EXPECT_GE(s.y[i], 0.0);
    EXPECT_LT(s.y[i], s.L[1]);
    EXPECT_GE(s.z[i], 0.0);
    EXPECT_LT(s.z[i], s.L[2]);
  }
}

const char* kOrtho = R"(ITEM: TIMESTEP
100
ITEM: NUMBER OF ATOMS
3
ITEM: BOX BOUNDS pp pp pp
-2 2
0 5
1 7
ITEM: ATOMS id type x y z radius
3 1 1.5 4.0 6.5 0.5
1 2 -1.0 1.0 2.0 0.6
2 1 2.5 -1.0 0.5 0.5
ITEM: TIMESTEP
200
ITEM: NUMBER OF ATOMS
2
ITEM: BOX BOUNDS pp pp pp
0 4
0 5
0 6
ITEM: ATOMS id x y z
7 1 1 1
5 2 2 2
)";

}  // namespace

TEST(LammpsDump, OrthogonalFramesSortedAndWrapped) {
  const auto frames = read_dump(scratch("ortho.dump", kOrtho));
  ASSERT_EQ(frames.size(), 2u);
  const DumpFrame& f = frames[0];
  EXPECT_EQ(f.timestep, 100);
  EXPECT_FALSE(f.triclinic);
  EXPECT_EQ(f.id, (std::vector<std::int64_t>{1, 2, 3}));
  EXPECT_EQ(f.type, (std::vector<int>{2, 1, 1}));
  EXPECT_EQ(f.snap.L[0], 4.0);
  EXPECT_EQ(f.snap.L[1], 5.0);
  EXPECT_EQ(f.snap.L[2], 6.0);
  EXPECT_EQ(f.snap.le_offset, 0.0);
  // Relative to the corner (-2, 0, 1), wrapped into [0, L).
  EXPECT_DOUBLE_EQ(f.snap.x[0], 1.0);
  EXPECT_DOUBLE_EQ(f.snap.z[0], 1.0);
  EXPECT_DOUBLE_EQ(f.snap.x[1], 0.5);  // 2.5 is past xhi = 2
  EXPECT_DOUBLE_EQ(f.snap.y[1], 4.0);  // -1 wraps to 4
  EXPECT_DOUBLE_EQ(f.snap.z[1], 5.5);  // 0.5 is below zlo = 1
  EXPECT_DOUBLE_EQ(f.snap.z[2], 5.5);
  EXPECT_DOUBLE_EQ(f.snap.radius[0], 0.6);
  EXPECT_EQ(frames[1].timestep, 200);
  EXPECT_EQ(frames[1].id, (std::vector<std::int64_t>{5, 7}));
  EXPECT_TRUE(frames[1].type.empty());
  EXPECT_TRUE(frames[1].snap.radius.empty());  // all 0.5
  EXPECT_EQ(frames[1].snap.time, 200.0);
  expect_wrapped(f.snap);
}

TEST(LammpsDump, TriclinicXzTiltIsTheLeesEdwardsOffset) {
  // Lx = 4, Lz = 6, xz = 1.5: bounds x from min(0, xz) = 0 to 4 + max(0, xz) = 5.5.
  const std::string text = R"(ITEM: TIMESTEP
0
ITEM: NUMBER OF ATOMS
3
ITEM: BOX BOUNDS xy xz yz pp pp pp
0 5.5 0
0 5 1.5
0 6 0
ITEM: ATOMS id x y z
1 2.0 1.0 6.5
2 5.0 1.0 5.0
3 1.0 1.0 -0.5
)";
  const auto f = read_dump(scratch("tri.dump", text)).at(0);
  EXPECT_TRUE(f.triclinic);
  EXPECT_EQ(f.snap.L[0], 4.0);
  EXPECT_EQ(f.snap.L[2], 6.0);
  EXPECT_EQ(f.snap.le_offset, 1.5);
  EXPECT_DOUBLE_EQ(f.snap.strain, 1.5 / 6.0);
  // Crossing z upwards shifts x back by the offset: (2, 6.5) is the image of (0.5, 0.5).
  EXPECT_DOUBLE_EQ(f.snap.x[0], 0.5);
  EXPECT_DOUBLE_EQ(f.snap.z[0], 0.5);
  // Inside the tilted cell but past x = Lx: only the x wrap.
  EXPECT_DOUBLE_EQ(f.snap.x[1], 1.0);
  EXPECT_DOUBLE_EQ(f.snap.z[1], 5.0);
  // Crossing z downwards shifts x forward: (1, -0.5) is the image of (2.5, 5.5).
  EXPECT_DOUBLE_EQ(f.snap.x[2], 2.5);
  EXPECT_DOUBLE_EQ(f.snap.z[2], 5.5);

  // A negative tilt (after a LAMMPS flip) gives the offset mapped into [0, Lx).
  const std::string neg = R"(ITEM: TIMESTEP
0
ITEM: NUMBER OF ATOMS
1
ITEM: BOX BOUNDS xy xz yz pp pp pp
-1 4 0
0 5 -1
0 6 0
ITEM: ATOMS id x y z
1 -0.5 1.0 3.0
)";
  const auto g = read_dump(scratch("neg.dump", neg)).at(0);
  EXPECT_EQ(g.snap.L[0], 4.0);
  EXPECT_EQ(g.lo[0], 0.0);
  EXPECT_EQ(g.snap.le_offset, 3.0);
  EXPECT_DOUBLE_EQ(g.snap.x[0], 3.5);
}

TEST(LammpsDump, ScaledCoordinatesInATiltedBox) {
  const std::string text = R"(ITEM: TIMESTEP
0
ITEM: NUMBER OF ATOMS
2
ITEM: BOX BOUNDS xy xz yz pp pp pp
0 5.5 0
0 5 1.5
0 6 0
ITEM: ATOMS id xs ys zs diameter
1 0.25 0.5 0.5 1.2
2 0.9 0.2 0.95 1.0
)";
  const auto f = read_dump(scratch("scaled.dump", text)).at(0);
  // x = xs Lx + zs xz: 1 + 0.75 = 1.75; y = 2.5; z = 3.
  EXPECT_DOUBLE_EQ(f.snap.x[0], 1.75);
  EXPECT_DOUBLE_EQ(f.snap.y[0], 2.5);
  EXPECT_DOUBLE_EQ(f.snap.z[0], 3.0);
  EXPECT_DOUBLE_EQ(f.snap.radius[0], 0.6);
  // x = 3.6 + 1.425 = 5.025 -> 1.025 after the x wrap; z = 5.7.
  EXPECT_NEAR(f.snap.x[1], 1.025, 1e-12);
  EXPECT_NEAR(f.snap.z[1], 5.7, 1e-12);
}

TEST(LammpsDump, FramesFromDebianLammps) {
  // tests/io/data/in.tiny-dump: 12 spheres, fix deform xz with flips, dumped as x y z and xs ys zs.
  const auto xyz = read_dump((data_dir() / "tiny-xyz.dump").string());
  const auto scaled = read_dump((data_dir() / "tiny-scaled.dump").string());
  ASSERT_EQ(xyz.size(), 4u);
  ASSERT_EQ(scaled.size(), 4u);
  // The tilt grows at erate 2 (d xz / dt = 2 Lz = 12) and LAMMPS flips it by Lx = 4 beyond Lx/2.
  const double expected_offset[4] = {0.0, 0.8, 1.6, 2.4};  // 4.8, 9.6, 14.4 mod 4
  for (std::size_t k = 0; k < 4; ++k) {
    const auto& a = xyz[k];
    const auto& b = scaled[k];
    EXPECT_EQ(a.timestep, static_cast<std::int64_t>(40 * k));
    EXPECT_NEAR(a.snap.le_offset, expected_offset[k], 1e-9) << k;
    EXPECT_NEAR(b.snap.le_offset, expected_offset[k], 1e-9) << k;
    ASSERT_EQ(a.id, b.id);
    ASSERT_EQ(a.size(), 12u);
    expect_wrapped(a.snap);
    expect_wrapped(b.snap);
    for (std::size_t i = 0; i < 12; ++i) {
      EXPECT_NEAR(le_distance(a.snap, a.snap.x[i], a.snap.y[i], a.snap.z[i], b.snap.x[i], b.snap.y[i], b.snap.z[i]),
                  0.0, 1e-9)
          << "frame " << k << " atom " << a.id[i];
      EXPECT_DOUBLE_EQ(a.snap.radius[i], 0.5);
      EXPECT_DOUBLE_EQ(b.snap.radius[i], 0.5);
    }
  }
  // The last frame is the state write_data saved: same points of the same LE box.
  const auto data = thicken::io::read_lammps_data((data_dir() / "tiny-final.data").string());
  const auto& last = xyz.back();
  ASSERT_EQ(data.size(), 12u);
  for (std::size_t i = 0; i < 12; ++i) {
    ASSERT_EQ(data.id[i], last.id[i]);
    EXPECT_NEAR(le_distance(last.snap, data.x[i] - data.lo[0], data.y[i] - data.lo[1], data.z[i] - data.lo[2],
                            last.snap.x[i], last.snap.y[i], last.snap.z[i]),
                0.0, 1e-9)
        << data.id[i];
  }
}

TEST(LammpsDump, WriterRoundTrip) {
  thicken::analysis::Snapshot s;
  s.L[0] = 11.64, s.L[1] = 10.0, s.L[2] = 12.5;
  s.le_offset = 8.3;  // > Lx / 2: written as a negative tilt
  s.time = 0.125;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 50; ++i) {
    s.x.push_back(u(rng) * s.L[0]);
    s.y.push_back(u(rng) * s.L[1]);
    s.z.push_back(u(rng) * s.L[2]);
    s.radius.push_back(0.5 + 0.1 * u(rng));
  }
  const std::string p = scratch("written.dump", "");
  {
    thicken::io::DumpWriter w(p, {.triclinic_always = true, .time = true});
    w.write(s, 1000);
    auto t = s;
    t.le_offset = 0.0;
    w.write(t, 2000);
  }
  const auto frames = read_dump(p);
  ASSERT_EQ(frames.size(), 2u);
  const auto& f = frames[0];
  EXPECT_EQ(f.timestep, 1000);
  EXPECT_TRUE(f.triclinic);
  EXPECT_NEAR(f.tilt[1], 8.3 - 11.64, 1e-12);
  EXPECT_NEAR(f.snap.le_offset, 8.3, 1e-12);
  EXPECT_EQ(f.snap.time, 0.125);
  for (int a = 0; a < 3; ++a) EXPECT_EQ(f.snap.L[a], s.L[a]);
  EXPECT_EQ(f.snap.x, s.x);  // shortest round-trip text: bit for bit
  EXPECT_EQ(f.snap.y, s.y);
  EXPECT_EQ(f.snap.z, s.z);
  EXPECT_EQ(f.snap.radius, s.radius);
  EXPECT_EQ(frames[1].snap.le_offset, 0.0);
  EXPECT_EQ(frames[1].snap.x, s.x);
}

TEST(LammpsDump, OrthogonalWriterWhenAsked) {
  thicken::analysis::Snapshot s;
  s.L[0] = s.L[1] = s.L[2] = 3.0;
  s.x = {0.5}, s.y = {1.0}, s.z = {2.5};
  const std::string p = scratch("ortho-written.dump", "");
  thicken::io::DumpWriter(p, {.triclinic_always = false}).write(s, 7);
  const auto f = read_dump(p).at(0);
  EXPECT_FALSE(f.triclinic);
  EXPECT_EQ(f.snap.x, s.x);
  EXPECT_EQ(f.snap.z, s.z);
}

// Our dump through Debian's LAMMPS (read_dump, then write_dump) and back: LAMMPS must see the
// same particles in the same Lees-Edwards box, whatever it does to wrap them into its tilted cell.
TEST(LammpsDump, LammpsReadsWhatWeWrite) {
  if (std::system("command -v lmp >/dev/null 2>&1") != 0) GTEST_SKIP() << "lmp (Debian lammps) not installed";
  thicken::analysis::Snapshot s;
  s.L[0] = 4.0, s.L[1] = 5.0, s.L[2] = 6.0;
  s.le_offset = 3.1;  // written as xz = -0.9
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 40; ++i) {
    s.x.push_back(u(rng) * s.L[0]);
    s.y.push_back(u(rng) * s.L[1]);
    s.z.push_back(u(rng) * s.L[2]);
  }
  const fs::path dir = fs::path(scratch("mine.dump", "")).parent_path();
  thicken::io::DumpWriter((dir / "mine.dump").string()).write(s, 500);
  std::ofstream(dir / "in.readback") << "units lj\natom_style sphere\nboundary p p p\n"
                                        "region box prism 0 4 0 5 0 6 0 0 0\ncreate_box 1 box\n"
                                        "read_dump mine.dump 500 x y z box yes add yes\n"
                                        "write_dump all custom back.dump id x y z modify sort id format float %.17g\n";
  const std::string cmd = "cd '" + dir.string() + "' && lmp -in in.readback -log none -screen none >/dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const auto back = read_dump((dir / "back.dump").string()).at(0);
  EXPECT_NEAR(back.snap.le_offset, 3.1, 1e-12);
  ASSERT_EQ(back.size(), 40u);
  for (std::size_t i = 0; i < 40; ++i) {
    ASSERT_EQ(back.id[i], static_cast<std::int64_t>(i + 1));
    EXPECT_NEAR(le_distance(s, s.x[i], s.y[i], s.z[i], back.snap.x[i], back.snap.y[i], back.snap.z[i]), 0.0, 1e-12);
  }
}

TEST(LammpsDump, OptionsGiveTimeAndStrain) {
  thicken::io::DumpReadOptions o;
  o.dt = 0.01;
  o.rate = 2.0;
  const auto xyz = read_dump((data_dir() / "tiny-xyz.dump").string(), o);
  EXPECT_DOUBLE_EQ(xyz[3].snap.time, 1.2);
  EXPECT_DOUBLE_EQ(xyz[3].snap.strain, 2.4);  // not the flipped tilt strain
}

TEST(LammpsDump, TruncatedAndMalformedFilesNameTheLine) {
  const std::string full = kOrtho;
  // Cut after the first atom line of the first frame (line 10).
  std::string cut = full.substr(0, full.find("1 2 -1.0"));
  std::string m = error_of(cut);
  EXPECT_NE(m.find("bad.dump:11: unexpected end of file: truncated frame at timestep 100: 'ITEM: ATOMS' on "
                   "line 9 promises 3 atom lines, found 1"),
            std::string::npos)
      << m;
  // One atom line missing, so the next frame's header comes too early (line 12).
  std::string missing = full;
  missing.erase(missing.find("2 1 2.5 -1.0 0.5 0.5\n"), 21);
  m = error_of(missing);
  EXPECT_NE(m.find("bad.dump:12: truncated frame at timestep 100"), std::string::npos) << m;
  // Cut inside the box bounds.
  m = error_of(full.substr(0, full.find("0 5\n1 7")));
  EXPECT_NE(m.find("bad.dump:7: unexpected end of file: expected the y bounds of the box"), std::string::npos) << m;
  // A bad number.
  std::string bad = full;
  bad.replace(bad.find("2.5 -1.0"), 3, "2.x");
  m = error_of(bad);
  EXPECT_NE(m.find("bad.dump:12: cannot read '2.x' as a number (x)"), std::string::npos) << m;
  // A short atom line.
  bad = full;
  bad.replace(bad.find("3 1 1.5 4.0 6.5 0.5"), 19, "3 1 1.5 4.0 6.5");
  m = error_of(bad);
  EXPECT_NE(m.find("bad.dump:10: expected 6 columns (id type x y z radius), got 5"), std::string::npos) << m;
  // Non-periodic and tilted-in-the-wrong-plane boxes.
  bad = full;
  bad.replace(bad.find("BOX BOUNDS pp pp pp"), 19, "BOX BOUNDS pp ff pp");
  m = error_of(bad);
  EXPECT_NE(m.find("bad.dump:5: boundary 'ff'"), std::string::npos) << m;
  m = error_of(
      "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n0\nITEM: BOX BOUNDS xy xz yz pp pp pp\n0 4 0.5\n0 4 0\n0 4 0\n"
      "ITEM: ATOMS id x y z\n");
  EXPECT_NE(m.find("bad.dump:8: box tilt xy = 0.5"), std::string::npos) << m;
  m = error_of(
      "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n1\nITEM: BOX BOUNDS pp pp pp\n0 4\n0 4\n0 4\n"
      "ITEM: ATOMS id type vx vy vz\n1 1 0 0 0\n");
  EXPECT_NE(m.find("bad.dump:9: the ATOMS columns have no positions"), std::string::npos) << m;
  m = error_of("hello\n");
  EXPECT_NE(m.find("bad.dump:1: expected 'ITEM: TIMESTEP'"), std::string::npos) << m;
  m = error_of("");
  EXPECT_NE(m.find("no frames"), std::string::npos) << m;
  bad = full;
  bad[bad.find("2 1 2.5")] = '3';
  m = error_of(bad);
  EXPECT_NE(m.find("atom id 3 appears twice"), std::string::npos) << m;
}
