#pragma once
#include <cstdint>
#include <string>

namespace thicken::app {

struct PackOptions {
  std::int64_t N = 1688;
  double phi = 0.56;
  std::uint64_t seed = 1;
  std::string output = "packed.data";
};

// `thicken pack`: an overlap-free random packing as a LAMMPS data file, so that thicken and LAMMPS
// can start from the same state (system.init, read_data).
int pack_command(const PackOptions& opt);

}  // namespace thicken::app
