#pragma once
// Reading LAMMPS data files with atom_style sphere (the peer's packings, scenes/peer/). The
// project's LAMMPS scripts shear with an xz tilt, i.e. x = flow and z = gradient as in thicken, so
// no axes are swapped here (docs/scenes.md, "Initial state from a LAMMPS data file").
#include <cstdint>
#include <string>
#include <vector>

namespace thicken::io {

struct LammpsData {
  std::int64_t natoms = 0;
  double lo[3] = {0, 0, 0};
  double hi[3] = {0, 0, 0};
  bool triclinic = false;  // an "xy xz yz" line was present
  double xy = 0, xz = 0, yz = 0;

  // Per atom, sorted by id (write_data emits processor order, which is not reproducible).
  std::vector<std::int64_t> id;
  std::vector<int> type;
  std::vector<double> diameter, density;
  std::vector<double> x, y, z;  // as written in the file (not wrapped)
  std::vector<int> ix, iy, iz;  // image flags; 0 when the file has none

  bool has_velocities = false;  // a Velocities section was present
  std::vector<double> vx, vy, vz, wx, wy, wz;

  double length(int axis) const { return hi[axis] - lo[axis]; }
  std::size_t size() const { return id.size(); }
};

// The whole file. InputError "file:line: reason" on anything malformed.
LammpsData read_lammps_data(const std::string& path);
// Only the header (atom count, box, tilt): cheap, for validating a scene's system.init.
LammpsData read_lammps_data_header(const std::string& path);

// Writes an atom_style sphere data file (orthogonal box, positions to 17 digits, diameter 1, density
// 6/pi so that m = 1) that both LAMMPS (read_data) and thicken (system.init) start from. Written to a
// temporary name and renamed. InputError naming the file if it cannot be written. With velocities, a
// Velocities section (atom_style sphere: vx vy vz wx wy wz) follows the atoms.
struct LammpsVelocities {
  std::vector<double> vx, vy, vz, wx, wy, wz;
};
void write_lammps_data(const std::string& path, const std::vector<double>& x, const std::vector<double>& y,
                       const std::vector<double>& z, const double L[3], const std::string& title,
                       const LammpsVelocities* velocities = nullptr);

}  // namespace thicken::io
