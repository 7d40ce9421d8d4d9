// `thicken export ovito`: one trajectory frame as a LAMMPS dump of the particles (OVITO columns) and
// its contacts as a dump local. The dump's positions are the trajectory's; the degrees add up to
// twice the bonds; the k-neighbour particles are those with degree >= k; the per-particle virials
// add up to the frame's pair stress; `thicken analyze` reads the dump back with the same contacts.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "io/h5.hpp"
#include "io/trajectory.hpp"
#include "tests/apps/run_thicken.hpp"

namespace thicken {
namespace {

namespace fs = std::filesystem;
using testing::sh;

fs::path tmp(const std::string& name) { return testing::scratch_path("thicken-test-ovito", name); }

struct Table {
  std::vector<std::string> names;
  std::vector<std::vector<double>> rows;
  double column(std::size_t r, const std::string& name) const {
    for (std::size_t c = 0; c < names.size(); ++c)
      if (names[c] == name) return rows[r][c];
    ADD_FAILURE() << "no column " << name;
    return NAN;
  }
};

// The rows after `ITEM: <item> ...` with its column names.
Table read_items(const fs::path& path, const std::string& item) {
  std::ifstream in(path);
  std::string line;
  Table t;
  bool body = false;
  while (std::getline(in, line)) {
    if (line.rfind("ITEM: " + item, 0) == 0) {
      std::istringstream h(line.substr(6 + item.size()));
      for (std::string w; h >> w;) t.names.push_back(w);
      body = true;
      continue;
    }
    if (!body) continue;
    std::istringstream r(line);
    std::vector<double> v;
    for (double x; r >> x;) v.push_back(x);
    EXPECT_EQ(v.size(), t.names.size()) << line;
    t.rows.push_back(v);
  }
  return t;
}

TEST(ExportOvito, FrameDumpAndBondsAgreeWithTheTrajectoryAndItsStress) {
  const fs::path scene = tmp("ovito.toml"), out = tmp("ovito.h5"), prefix = tmp("frame");
  std::ofstream(scene) << "[system]\nN = 400\nphi = 0.56\nseed = 4\n[flow]\nrate = 8.0\n[contact]\nk0 = 1e5\n"
                       << "[thermal]\nlubrication_noise = true\n[run]\nstrain = 0.7\nstrain_min = 0.1\n"
                       << "[output]\ntrajectory_every = 0.35\nsample_every = 1e-9\n[analysis]\nenabled = false\n";
  ASSERT_EQ(sh("run " + scene.string() + " --quiet -o " + out.string()).code, 0);
  const auto r = sh("export ovito " + out.string() + " --frame 1 --k 2 -o " + prefix.string());
  ASSERT_EQ(r.code, 0) << r.out;
  const Table atoms = read_items(prefix.string() + ".dump", "ATOMS");
  const Table bonds = read_items(prefix.string() + ".bonds.dump", "ENTRIES");
  const auto frame = io::read_trajectory_frame(out.string(), 1);
  ASSERT_EQ(atoms.rows.size(), frame.snap.size());
  double degrees = 0, sxz = 0;
  for (std::size_t i = 0; i < atoms.rows.size(); ++i) {
    EXPECT_EQ(atoms.column(i, "id"), double(i + 1));
    EXPECT_EQ(atoms.column(i, "x"), frame.snap.x[i]);  // shortest round-trip text: the same double
    EXPECT_EQ(atoms.column(i, "z"), frame.snap.z[i]);
    const double degree = atoms.column(i, "degree");
    degrees += degree;
    EXPECT_EQ(atoms.column(i, "type") == 2, degree >= 2) << "type 2 = k-neighbour particle, particle " << i;
    EXPECT_EQ(atoms.column(i, "cluster") >= 0, degree >= 2) << i;
    sxz += atoms.column(i, "c_virial[5]");
  }
  // The images in the dump unwrap with the dump's own box (its tilt in [-Lx/2, Lx/2)) to the
  // trajectory's unwrapped positions (H5MD: c = (le_offset, 0, Lz)).
  double xz = NAN;
  {
    std::ifstream in(prefix.string() + ".dump");
    std::string line;
    while (std::getline(in, line) && line.rfind("ITEM: BOX BOUNDS", 0) != 0) {
    }
    std::getline(in, line), std::getline(in, line);
    std::istringstream(line) >> xz >> xz >> xz;
  }
  ASSERT_TRUE(std::isfinite(xz));
  const double Lx = frame.snap.L[0];
  for (std::size_t i = 0; i < atoms.rows.size(); ++i) {
    const double from_dump = atoms.column(i, "x") + atoms.column(i, "ix") * Lx + atoms.column(i, "iz") * xz;
    const double from_h5 =
        frame.snap.x[i] + double(frame.image[3 * i]) * Lx + double(frame.image[3 * i + 2]) * frame.snap.le_offset;
    EXPECT_NEAR(from_dump, from_h5, 1e-9 * Lx) << "particle " << i;
  }
  EXPECT_GT(degrees, 0.0);
  EXPECT_EQ(degrees, 2.0 * double(bonds.rows.size()));
  for (std::size_t b = 0; b < bonds.rows.size(); ++b) {
    const auto i = static_cast<std::size_t>(bonds.column(b, "batom1")) - 1,
               j = static_cast<std::size_t>(bonds.column(b, "batom2")) - 1;
    ASSERT_LT(i, j);
    ASSERT_LT(j, frame.snap.size());
    // A bond joins two particles in contact: their distance under the minimum (LE) image is below d.
    double dz = frame.snap.z[j] - frame.snap.z[i], dx = frame.snap.x[j] - frame.snap.x[i],
           dy = frame.snap.y[j] - frame.snap.y[i];
    const double Lx = frame.snap.L[0], Ly = frame.snap.L[1], Lz = frame.snap.L[2];
    const double cz = std::round(dz / Lz);
    dz -= cz * Lz, dx -= cz * frame.snap.le_offset;
    dx -= Lx * std::round(dx / Lx), dy -= Ly * std::round(dy / Ly);
    EXPECT_LT(std::sqrt(dx * dx + dy * dy + dz * dz), 1.0 + 1e-12) << "bond " << b;
    EXPECT_EQ(bonds.column(b, "k_bond"), atoms.column(i, "degree") >= 2 && atoms.column(j, "degree") >= 2 ? 1.0 : 0.0);
  }
  // The frame's step has a one-step sample (sample_every below a step): its pair stress.
  const auto file = io::h5::File::open(out.string());
  const auto strain = file.read<double>("timeseries/strain"), stress = file.read<double>("timeseries/stress"),
             kinetic = file.read<double>("timeseries/stress_kinetic");
  const auto row = std::find(strain.begin(), strain.end(), frame.snap.strain) - strain.begin();
  ASSERT_LT(static_cast<std::size_t>(row), strain.size());
  const double volume = frame.snap.L[0] * frame.snap.L[1] * frame.snap.L[2];
  const double pair = stress[6 * row + 4] - kinetic[6 * row + 4];
  EXPECT_NEAR(sxz / volume, pair, 1e-9 * std::abs(pair));

  // thicken analyze reads the exported dump: the same contacts.
  const fs::path an = tmp("ovito-analysis.h5");
  fs::remove(an);
  const auto a = sh("analyze " + prefix.string() + ".dump --strain-min -1 -o " + an.string());
  ASSERT_EQ(a.code, 0) << a.out;
  EXPECT_EQ(io::h5::File::open(an.string()).read<double>("analysis/n_contacts").at(0), double(bonds.rows.size()));
}

TEST(ExportOvito, AFrameOutsideTheTrajectoryIsRefusedNamingIt) {
  const fs::path scene = tmp("ovito-bad.toml"), out = tmp("ovito-bad.h5");
  std::ofstream(scene) << "[system]\nN = 400\nphi = 0.5\n[flow]\nrate = 5.0\n[run]\nstrain = 0.2\nstrain_min = 0.1\n"
                       << "[output]\ntrajectory_every = 0.1\n[analysis]\nenabled = false\n";
  ASSERT_EQ(sh("run " + scene.string() + " --quiet -o " + out.string()).code, 0);
  const auto r = sh("export ovito " + out.string() + " --frame 7 -o " + tmp("never").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("--frame 7"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(tmp("never").string() + ".dump"));
}

}  // namespace
}  // namespace thicken
