#pragma once
// The shear stress of a LAMMPS run from its log (the peer of validation/flow_curve.sh, docs/validation.md):
// the thermo block of `thermo_style custom step time v_sxz` (validation/flow_curve/peer-flow.lmp), that
// is the header line `Step Time v_sxz` and one line per thermo output, `<step> <time> <sxz>`, up to
// LAMMPS' `Loop time ...` line. sxz is the xz shear stress (in.peer: v_sxz = -c_p[5], the pressure
// tensor's xz with the sign of a stress). Lines before and after the block are LAMMPS' own and
// ignored; inside it, `WARNING: ...` lines are skipped.
//
// Refused (InputError naming the file, and the line where there is one): a log without that block,
// or with no row in it; a second such block (one run per log); a row that is not three finite
// numbers; a block without its `Loop time` line (the run did not finish: killed, or still running).
#include <cstdint>
#include <string>
#include <vector>

namespace thicken::io {

struct StressLog {
  std::vector<std::int64_t> step;
  std::vector<double> time, sxz;  // time in LAMMPS' units (tau0 for the peer), sxz in kT/d^3
};

StressLog read_stress_log(const std::string& path);

}  // namespace thicken::io
