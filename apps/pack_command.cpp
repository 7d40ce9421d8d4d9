#include "apps/pack_command.hpp"

#include <fmt/format.h>

#include <cstdio>

#include "engine/errors.hpp"
#include "engine/packing.hpp"
#include "io/lammps_data.hpp"
#include "io/output_lock.hpp"
#include "io/output_path.hpp"

namespace thicken::app {

int pack_command(const PackOptions& opt) {
  if (opt.N < 1 || opt.N >= (std::int64_t(1) << 31))
    throw InputError(fmt::format("thicken pack: --N: must be in [1, 2^31), got {}", opt.N));
  if (!(opt.phi > 0 && opt.phi <= kRandomClosePacking))
    throw InputError(fmt::format("thicken pack: --phi: must be in (0, {}], got {}", kRandomClosePacking, opt.phi));
  // positions, cells and the written text: well under 1 KB per sphere, as the scene check assumes
  if (const double avail = io::mem_available(); avail > 0 && 1024.0 * double(opt.N) > avail)
    throw InputError(fmt::format("thicken pack: --N: {} spheres need about {:.3g} GB, but only {:.3g} GB is available",
                                 opt.N, 1024.0 * double(opt.N) / 1e9, avail / 1e9));
  io::check_output_path(opt.output, "-o");
  const io::OutputLock lock(opt.output, "pack");  // never a file another command is writing
  const double L = packing_box_length(opt.N, opt.phi);
  const Packing p = make_packing(opt.N, L, opt.seed);
  const double box[3] = {p.L, p.L, p.L};
  io::write_lammps_data(opt.output, p.x, p.y, p.z, box,
                        fmt::format("thicken pack: N {} phi {} seed {} (d = 1, m = 1)", opt.N, opt.phi, opt.seed));
  const double dmin = min_pair_distance(p.x, p.y, p.z, p.L, 1.0);
  std::printf("pack: %lld spheres, L %.6g, phi %.6g, min centre distance %.6f d -> %s\n", static_cast<long long>(opt.N),
              p.L, opt.N * 0.5235987755982988 / (p.L * p.L * p.L), dmin, opt.output.c_str());
  return 0;
}

}  // namespace thicken::app
