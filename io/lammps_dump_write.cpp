// Writing LAMMPS text dumps from snapshots: readable by OVITO, by LAMMPS' read_dump and by
// DumpReader. Numbers use the shortest text that reads back to the same double.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "engine/errors.hpp"
#include "io/lammps_dump.hpp"

namespace thicken::io {

DumpWriter::DumpWriter(const std::string& path, DumpWriteOptions options)
    : path_(path), out_(path, std::ios::binary | std::ios::trunc), opt_(options) {
  if (!out_) throw InputError(fmt::format("{}: cannot create dump file ({})", path, std::strerror(errno)));
}

void DumpWriter::write(const analysis::Snapshot& s, std::int64_t timestep, const std::vector<std::int64_t>* ids,
                       const std::vector<int>* types) {
  const std::size_t n = s.size();
  if (s.y.size() != n || s.z.size() != n || (!s.radius.empty() && s.radius.size() != n) ||
      (ids && ids->size() != n) || (types && types->size() != n))
    throw std::invalid_argument("DumpWriter::write: per-particle arrays of different lengths");
  const double Lx = s.L[0], Ly = s.L[1], Lz = s.L[2];
  // LAMMPS refuses tilts beyond half the box; an offset and offset - Lx are the same box.
  double xz = std::fmod(s.le_offset, Lx);
  if (xz >= 0.5 * Lx) xz -= Lx;
  if (xz < -0.5 * Lx) xz += Lx;
  const bool tri = opt_.triclinic_always || xz != 0.0;

  fmt::memory_buffer b;
  auto out = std::back_inserter(b);
  fmt::format_to(out, "ITEM: TIMESTEP\n{}\n", timestep);
  if (opt_.time) fmt::format_to(out, "ITEM: TIME\n{}\n", s.time);
  fmt::format_to(out, "ITEM: NUMBER OF ATOMS\n{}\n", n);
  if (tri) {
    // The file holds the bounding box of the tilted cell (Howto_triclinic).
    fmt::format_to(out, "ITEM: BOX BOUNDS xy xz yz pp pp pp\n{} {} 0\n0 {} {}\n0 {} 0\n", std::min(0.0, xz),
                   Lx + std::max(0.0, xz), Ly, xz, Lz);
  } else {
    fmt::format_to(out, "ITEM: BOX BOUNDS pp pp pp\n0 {}\n0 {}\n0 {}\n", Lx, Ly, Lz);
  }
  fmt::format_to(out, "ITEM: ATOMS id type x y z radius\n");
  for (std::size_t i = 0; i < n; ++i)
    fmt::format_to(out, "{} {} {} {} {} {}\n", ids ? (*ids)[i] : static_cast<std::int64_t>(i + 1),
                   types ? (*types)[i] : 1, s.x[i], s.y[i], s.z[i], s.radius.empty() ? 0.5 : s.radius[i]);
  out_.write(b.data(), static_cast<std::streamsize>(b.size()));
  if (!out_) throw InputError(fmt::format("{}: cannot write dump frame at timestep {}", path_, timestep));
}

void DumpWriter::flush() { out_.flush(); }

}  // namespace thicken::io
