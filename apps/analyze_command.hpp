#pragma once
#include <string>
#include <vector>

namespace thicken::app {

struct AnalyzeOptions {
  std::vector<std::string> files;  // thicken HDF5 outputs with a trajectory, or LAMMPS text dumps
  std::string output = "analysis.h5";
  std::vector<int> k = {2, 3, 4, 5, 6};
  double slab_width = 0.45;
  std::string criterion = "slab";
  bool kcore = false;
  double strain_min = 0.0;
  bool strain_min_given = false;  // not given: every frame is averaged (frame 0 of a dump has strain 0)
  double dt = 0.0, rate = 0.0;    // for LAMMPS dumps: strain = rate * timestep * dt
  bool dt_given = false, rate_given = false;
  std::string stress_log;  // the LAMMPS peer's thermo log (apps/peer_eta.hpp): its eta_r into /summary
  double eta0 = 1.0;       // with stress_log: eta_r = sxz / (eta0 rate)
  bool eta0_given = false;
  bool json = false;
};

// `thicken analyze`: the in-situ analyses on files; returns the exit code.
int analyze_command(const AnalyzeOptions& opt);

}  // namespace thicken::app
