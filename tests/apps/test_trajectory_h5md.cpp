// The trajectory in the H5MD layout: MDAnalysis (Debian's python3-mdanalysis) opens it and sees the
// positions, velocities and the Lees-Edwards box; position + image . edges is continuous; the
// per-particle virials add up to the frame's pair stress; `thicken analyze` reads it back.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "io/h5.hpp"
#include "io/trajectory.hpp"
#include "tests/apps/run_thicken.hpp"

namespace thicken {
namespace {

namespace fs = std::filesystem;
using testing::sh;

fs::path tmp(const std::string& name) { return testing::scratch_path("thicken-test-h5md", name); }

// Frames every 0.05 strain; a stress sample every step (sample_every below one step's strain), so
// that each frame's step has a sample of its own stress alone.
const fs::path& trajectory_file() {
  static const fs::path out = [] {
    // One file per test process: CTest runs the tests of this file side by side.
    const std::string tag = std::to_string(::getpid());
    const fs::path scene = tmp("h5md-" + tag + ".toml"), o = tmp("h5md-" + tag + ".h5");
    std::ofstream(scene) << "[system]\nN = 400\nphi = 0.5\nseed = 3\n[flow]\nrate = 5.0\n[contact]\nk0 = 1e5\n"
                         << "[thermal]\nlubrication_noise = true\n[run]\nstrain = 0.8\nstrain_min = 0.1\n"
                         << "[output]\ntrajectory_every = 0.05\nsample_every = 1e-9\n[analysis]\nenabled = false\n";
    const auto r = sh("run " + scene.string() + " --quiet --threads 2 -o " + o.string());
    EXPECT_EQ(r.code, 0) << r.out;
    return o;
  }();
  return out;
}

TEST(TrajectoryH5md, MDAnalysisOpensItWithItsPositionsBoxAndFrames) {
  const fs::path& f = trajectory_file();
  if (std::system("/usr/bin/python3 -c 'import MDAnalysis' > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "python3-mdanalysis is not installed (scripts/setup.sh installs it)";
  const std::size_t frames = io::trajectory_frames(f.string());
  EXPECT_EQ(frames, 16u);
  const std::string cmd = std::string("/usr/bin/python3 ") + THICKEN_SOURCE_DIR +
                          "/tests/apps/scripts/check_h5md_mdanalysis.py " + f.string() + " 400 " +
                          std::to_string(frames) + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  char buf[4096];
  while (std::size_t n = std::fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  EXPECT_EQ(pclose(p), 0) << out;
}

TEST(TrajectoryH5md, HasTheH5mdMetadataAndTheLeesEdwardsEdge) {
  const auto file = io::h5::File::open(trajectory_file().string());
  const auto h5md = file.open_group("h5md");
  EXPECT_TRUE(h5md.has_attr("version"));
  EXPECT_EQ(file.open_group("h5md/creator").attr_string("name"), "thicken");
  const auto edges = file.read<double>("particles/all/box/edges/value");
  const auto offset = file.read<double>("observables/le_offset/value");
  const auto strain = file.read<double>("observables/strain/value");
  ASSERT_EQ(edges.size(), 9 * offset.size());
  for (std::size_t k = 0; k < offset.size(); ++k) {
    const double Lx = edges[9 * k], Lz = edges[9 * k + 8];
    EXPECT_EQ(edges[9 * k + 6], offset[k]) << "c = (le_offset, 0, Lz), frame " << k;
    // The offset is the strain times Lz, modulo Lx.
    EXPECT_NEAR(offset[k], std::fmod(strain[k] * Lz, Lx), 1e-9 * Lx) << k;
  }
}

TEST(TrajectoryH5md, PerParticleVirialsAddUpToTheFramesPairStress) {
  // The sample of the frame's step is that step's stress: the per-particle virials summed over the
  // particles and divided by the volume are its pair part (all but kinetic), to rounding.
  const auto file = io::h5::File::open(trajectory_file().string());
  const auto strain = file.read<double>("timeseries/strain"), stress = file.read<double>("timeseries/stress"),
             kinetic = file.read<double>("timeseries/stress_kinetic");
  const std::size_t frames = io::trajectory_frames(trajectory_file().string());
  int checked = 0;
  for (std::size_t k = 0; k < frames; ++k) {
    const auto f = io::read_trajectory_frame(trajectory_file().string(), static_cast<std::int64_t>(k));
    ASSERT_EQ(f.virial.size(), 6 * f.snap.size());
    const auto row = std::find(strain.begin(), strain.end(), f.snap.strain) - strain.begin();
    ASSERT_LT(static_cast<std::size_t>(row), strain.size()) << "no sample at the frame's strain " << f.snap.strain;
    const double volume = f.snap.L[0] * f.snap.L[1] * f.snap.L[2];
    for (int c = 0; c < 6; ++c) {
      double sum = 0, scale = 0;
      for (std::size_t i = 0; i < f.snap.size(); ++i)
        sum += f.virial[6 * i + c], scale += std::abs(f.virial[6 * i + c]);
      const double pair = stress[6 * row + c] - kinetic[6 * row + c];
      EXPECT_NEAR(sum / volume, pair, 1e-12 * scale / volume + 1e-12 * std::abs(pair))
          << "frame " << k << " component " << c;
    }
    ++checked;
  }
  EXPECT_EQ(checked, 16);
}

TEST(TrajectoryH5md, ThickenAnalyzeReadsItBack) {
  const fs::path o = tmp("h5md-analysis-" + std::to_string(::getpid()) + ".h5");
  fs::remove(o);
  const auto r = sh("analyze " + trajectory_file().string() + " --strain-min 0.3 -o " + o.string());
  ASSERT_EQ(r.code, 0) << r.out;
  const auto file = io::h5::File::open(o.string());
  const auto strain = file.read<double>("analysis/strain");
  const auto frames = io::read_trajectory(trajectory_file().string());
  ASSERT_EQ(strain.size(), frames.size());  // every frame analysed (strain-min is the averages' window)
  for (std::size_t k = 0; k < frames.size(); ++k) EXPECT_EQ(strain[k], frames[k].strain) << k;
}

}  // namespace
}  // namespace thicken
