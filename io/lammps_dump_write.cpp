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

namespace {
// TIMESTEP, optionally TIME, the count line and the box, as LAMMPS writes them.
void write_header(fmt::memory_buffer& b, const analysis::Snapshot& s, std::int64_t timestep,
                  const DumpWriteOptions& opt, const char* count_item, std::size_t count) {
  const double Lx = s.L[0], Ly = s.L[1], Lz = s.L[2];
  // LAMMPS refuses tilts beyond half the box; an offset and offset - Lx are the same box.
  double xz = std::fmod(s.le_offset, Lx);
  if (xz >= 0.5 * Lx) xz -= Lx;
  if (xz < -0.5 * Lx) xz += Lx;
  const bool tri = opt.triclinic_always || xz != 0.0;
  auto out = std::back_inserter(b);
  fmt::format_to(out, "ITEM: TIMESTEP\n{}\n", timestep);
  if (opt.time) fmt::format_to(out, "ITEM: TIME\n{}\n", s.time);
  fmt::format_to(out, "ITEM: {}\n{}\n", count_item, count);
  if (tri) {
    // The file holds the bounding box of the tilted cell (Howto_triclinic).
    fmt::format_to(out, "ITEM: BOX BOUNDS xy xz yz pp pp pp\n{} {} 0\n0 {} {}\n0 {} 0\n", std::min(0.0, xz),
                   Lx + std::max(0.0, xz), Ly, xz, Lz);
  } else {
    fmt::format_to(out, "ITEM: BOX BOUNDS pp pp pp\n0 {}\n0 {}\n0 {}\n", Lx, Ly, Lz);
  }
}
}  // namespace

void DumpWriter::write(const analysis::Snapshot& s, std::int64_t timestep, const std::vector<std::int64_t>* ids,
                       const std::vector<int>* types, const std::vector<DumpColumn>& columns) {
  const std::size_t n = s.size();
  bool sizes_ok = s.y.size() == n && s.z.size() == n && (s.radius.empty() || s.radius.size() == n) &&
                  (!ids || ids->size() == n) && (!types || types->size() == n);
  for (const auto& c : columns) sizes_ok = sizes_ok && c.values && c.values->size() == n;
  if (!sizes_ok) throw std::invalid_argument("DumpWriter::write: per-particle arrays of different lengths");
  fmt::memory_buffer b;
  write_header(b, s, timestep, opt_, "NUMBER OF ATOMS", n);
  auto out = std::back_inserter(b);
  fmt::format_to(out, "ITEM: ATOMS id type x y z radius");
  for (const auto& c : columns) fmt::format_to(out, " {}", c.name);
  fmt::format_to(out, "\n");
  for (std::size_t i = 0; i < n; ++i) {
    fmt::format_to(out, "{} {} {} {} {} {}", ids ? (*ids)[i] : static_cast<std::int64_t>(i + 1),
                   types ? (*types)[i] : 1, s.x[i], s.y[i], s.z[i], s.radius.empty() ? 0.5 : s.radius[i]);
    for (const auto& c : columns) fmt::format_to(out, " {}", (*c.values)[i]);
    fmt::format_to(out, "\n");
  }
  out_.write(b.data(), static_cast<std::streamsize>(b.size()));
  if (!out_)
    throw IoError(
        fmt::format("{}: cannot write dump frame at timestep {} ({})", path_, timestep, std::strerror(errno)));
}

void DumpWriter::write_local(const analysis::Snapshot& box, std::int64_t timestep,
                             const std::vector<std::string>& names, const std::vector<double>& rows) {
  if (names.empty() || rows.size() % names.size() != 0)
    throw std::invalid_argument("DumpWriter::write_local: rows are not whole entries");
  const std::size_t entries = rows.size() / names.size();
  fmt::memory_buffer b;
  write_header(b, box, timestep, opt_, "NUMBER OF ENTRIES", entries);
  auto out = std::back_inserter(b);
  fmt::format_to(out, "ITEM: ENTRIES index");
  for (const auto& c : names) fmt::format_to(out, " {}", c);
  fmt::format_to(out, "\n");
  for (std::size_t e = 0; e < entries; ++e) {
    fmt::format_to(out, "{}", e + 1);
    for (std::size_t c = 0; c < names.size(); ++c) fmt::format_to(out, " {}", rows[e * names.size() + c]);
    fmt::format_to(out, "\n");
  }
  out_.write(b.data(), static_cast<std::streamsize>(b.size()));
  if (!out_)
    throw IoError(
        fmt::format("{}: cannot write dump local frame at timestep {} ({})", path_, timestep, std::strerror(errno)));
}

void DumpWriter::flush() {
  out_.flush();
  if (!out_) throw IoError(fmt::format("{}: cannot write the dump ({})", path_, std::strerror(errno)));
}

}  // namespace thicken::io
