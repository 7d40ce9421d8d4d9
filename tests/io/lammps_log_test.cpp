// The thermo block `Step Time v_sxz` of a LAMMPS log (io/lammps_log.hpp): LAMMPS' own lines around
// it ignored, warnings inside it skipped, both header layouts (2021's and the padded newer one);
// refusals name the file (tests/apps/test_bad_input_matrix.cpp has the rest).
#include "io/lammps_log.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "engine/errors.hpp"

namespace fs = std::filesystem;
using thicken::InputError;
using thicken::io::read_stress_log;

namespace {

std::string scratch(const std::string& name, const std::string& text) {
  const fs::path dir = fs::path(THICKEN_BINARY_DIR) / "test-scratch" / "lammps_log";
  fs::create_directories(dir);
  std::ofstream(dir / name) << text;
  return (dir / name).string();
}

TEST(LammpsLog, ReadsTheStressBlockAndNothingElse) {
  const auto p = scratch("peer.log",
                         "LAMMPS (29 Sep 2021 - Update 2)\n"
                         "thermo_style custom step time v_sxz\n"
                         "Step Temp E_pair \n       0    1.0    2.0 \n"  // another block: not this one
                         "Per MPI rank memory allocation (min/avg/max) = 12.57 | 12.57 | 12.57 Mbytes\n"
                         "Step Time v_sxz \n"
                         "       0            0    401.02472 \n"
                         "     430 0.00033353896     6452.275 \n"
                         "WARNING: Pair brownian needs newton pair on for momentum conservation (src/x.cpp:459)\n"
                         "     860 0.00066707792    -8517.4952 \n"
                         "Loop time of 2.5 on 1 procs for 860 steps with 1688 atoms\n"
                         "\n   100   200   300\nTotal wall time: 0:00:02\n");
  const auto log = read_stress_log(p);
  ASSERT_EQ(log.step.size(), 3u);
  EXPECT_EQ(log.step, (std::vector<std::int64_t>{0, 430, 860}));
  EXPECT_EQ(log.time[1], 0.00033353896);
  EXPECT_EQ(log.sxz[2], -8517.4952);
  // a newer LAMMPS pads its header and rows
  const auto padded =
      read_stress_log(scratch("new.log",
                              "   Step          Time          v_sxz    \n         0   0              12.5         \n"
                              "Loop time of 1 on 1 procs for 0 steps with 2 atoms\n"));
  EXPECT_EQ(padded.sxz, std::vector<double>{12.5});
}

TEST(LammpsLog, ALogWithoutTheBlockOrWithAnEmptyOneIsRefusedNamingIt) {
  const auto none = scratch("none.log", "LAMMPS (29 Sep 2021)\nStep Temp\n0 1\nLoop time of 1\n");
  try {
    read_stress_log(none);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(none + ": no thermo block 'Step Time v_sxz'"), std::string::npos) << e.what();
  }
  const auto empty = scratch("empty.log", "Step Time v_sxz\nLoop time of 1\n");
  try {
    read_stress_log(empty);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(empty + ": the thermo block 'Step Time v_sxz' has no rows"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(read_stress_log(scratch("row.log", "Step Time v_sxz\n0 0 nan\nLoop time of 1\n")), InputError);
  EXPECT_THROW(read_stress_log(scratch("short.log", "Step Time v_sxz\n0 0 1\n10 0.1\nLoop time of 1\n")), InputError);
}

}  // namespace
