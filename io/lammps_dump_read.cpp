// Reading LAMMPS text dumps. Box conventions: https://docs.lammps.org/Howto_triclinic.html; a
// triclinic dump gives the bounding box, from which
//   xlo = xlo_bound - min(0, xy, xz, xy + xz), xhi = xhi_bound - max(0, xy, xz, xy + xz),
//   ylo = ylo_bound - min(0, yz),              yhi = yhi_bound - max(0, yz).
#include "io/lammps_dump.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <unordered_set>

#include "engine/errors.hpp"

namespace thicken::io {

void wrap_lees_edwards(const double L[3], double offset, double& x, double& y, double& z) {
  const double nz = std::floor(z / L[2]);
  z -= nz * L[2];
  x -= nz * offset;  // the image nz boxes up sits nz * offset further along x
  x -= L[0] * std::floor(x / L[0]);
  y -= L[1] * std::floor(y / L[1]);
  // floor can land exactly on L for tiny negative inputs; keep the half-open interval.
  if (x >= L[0]) x -= L[0];
  if (y >= L[1]) y -= L[1];
  if (z >= L[2]) z -= L[2];
}

namespace {

bool starts_with(std::string_view s, std::string_view p) { return s.substr(0, p.size()) == p; }

int find_col(const std::vector<std::string>& cols, std::initializer_list<const char*> names) {
  for (const char* n : names)
    for (std::size_t i = 0; i < cols.size(); ++i)
      if (cols[i] == n) return static_cast<int>(i);
  return -1;
}

}  // namespace

DumpReader::DumpReader(const std::string& path, DumpReadOptions options) : in_(path), opt_(options) {}

std::vector<DumpFrame> read_dump(const std::string& path, DumpReadOptions options) {
  DumpReader r(path, options);
  std::vector<DumpFrame> frames;
  DumpFrame f;
  while (r.next(f)) frames.push_back(std::move(f));
  if (frames.empty()) throw InputError(fmt::format("{}: no frames (not a LAMMPS dump file?)", path));
  return frames;
}

bool DumpReader::next(DumpFrame& f) {
  // Skip blank lines between frames; the end of the file here is the normal end.
  do {
    if (!in_.next(line_)) return false;
  } while (line_.find_first_not_of(" \t") == std::string::npos);
  if (!starts_with(line_, "ITEM: TIMESTEP")) in_.fail(fmt::format("expected 'ITEM: TIMESTEP', got '{}'", line_));
  f = DumpFrame{};
  auto value_line = [&](const char* what) {
    if (!in_.next(line_)) in_.fail_eof(fmt::format("expected the {}", what));
    split_ws(line_, tok_);
    if (tok_.size() != 1) in_.fail(fmt::format("expected the {} alone on the line", what));
  };
  value_line("timestep");
  f.timestep = in_.to_int(tok_[0], "timestep");
  double item_time = NAN;
  std::int64_t natoms = -1;
  // Items up to ATOMS, in LAMMPS' order but tolerant of the optional UNITS and TIME.
  while (true) {
    if (!in_.next(line_)) in_.fail_eof(fmt::format("frame at timestep {} ends before 'ITEM: ATOMS'", f.timestep));
    if (starts_with(line_, "ITEM: UNITS")) {
      value_line("units");
    } else if (starts_with(line_, "ITEM: TIME")) {
      value_line("time");
      item_time = in_.to_double(tok_[0], "time");
    } else if (starts_with(line_, "ITEM: NUMBER OF ATOMS")) {
      value_line("number of atoms");
      natoms = in_.to_int(tok_[0], "number of atoms");
      if (natoms < 0) in_.fail(fmt::format("negative number of atoms {}", natoms));
    } else if (starts_with(line_, "ITEM: BOX BOUNDS")) {
      read_box(f, line_);
    } else if (starts_with(line_, "ITEM: ATOMS")) {
      if (natoms < 0) in_.fail("'ITEM: ATOMS' before 'ITEM: NUMBER OF ATOMS'");
      if (f.snap.L[0] <= 0) in_.fail("'ITEM: ATOMS' before 'ITEM: BOX BOUNDS'");
      read_atoms(f, natoms, in_.line_no());
      break;
    } else {
      in_.fail(fmt::format("unexpected line '{}' in the frame at timestep {}", line_, f.timestep));
    }
  }
  const double tilt_strain = f.tilt[1] / f.snap.L[2];
  if (opt_.dt > 0) {
    f.snap.time = static_cast<double>(f.timestep) * opt_.dt;
    f.snap.strain = opt_.rate > 0 ? opt_.rate * f.snap.time : tilt_strain;
  } else {
    f.snap.time = std::isnan(item_time) ? static_cast<double>(f.timestep) : item_time;
    f.snap.strain = tilt_strain;
  }
  return true;
}

void DumpReader::read_box(DumpFrame& f, const std::string& header) {
  split_ws(header, tok_);  // ITEM: BOX BOUNDS [xy xz yz] [pp pp pp]
  std::vector<std::string> words(tok_.begin() + 3, tok_.end());
  f.triclinic = words.size() >= 3 && words[0] == "xy" && words[1] == "xz" && words[2] == "yz";
  const std::size_t flags_at = f.triclinic ? 3 : 0;
  for (std::size_t i = flags_at; i < words.size(); ++i)
    if (words[i] != "pp") in_.fail(fmt::format("boundary '{}': thicken needs a periodic box ('pp pp pp')", words[i]));
  double bound_lo[3], bound_hi[3];
  const char* axes[3] = {"x", "y", "z"};
  for (int a = 0; a < 3; ++a) {
    if (!in_.next(line_)) in_.fail_eof(fmt::format("expected the {} bounds of the box", axes[a]));
    split_ws(line_, tok_);
    const std::size_t want = f.triclinic ? 3 : 2;
    if (tok_.size() != want)
      in_.fail(fmt::format("expected {} numbers for the {} bounds{}, got {}", want, axes[a],
                           f.triclinic ? " and tilt" : "", tok_.size()));
    bound_lo[a] = in_.to_double(tok_[0], fmt::format("{}lo", axes[a]));
    bound_hi[a] = in_.to_double(tok_[1], fmt::format("{}hi", axes[a]));
    if (f.triclinic) f.tilt[a] = in_.to_double(tok_[2], a == 0 ? "xy" : a == 1 ? "xz" : "yz");
  }
  const double xy = f.tilt[0], xz = f.tilt[1], yz = f.tilt[2];
  const double lo[3] = {bound_lo[0] - std::min({0.0, xy, xz, xy + xz}), bound_lo[1] - std::min(0.0, yz), bound_lo[2]};
  const double hi[3] = {bound_hi[0] - std::max({0.0, xy, xz, xy + xz}), bound_hi[1] - std::max(0.0, yz), bound_hi[2]};
  for (int a = 0; a < 3; ++a) {
    f.lo[a] = lo[a];
    f.snap.L[a] = hi[a] - lo[a];
    if (!(f.snap.L[a] > 0)) in_.fail(fmt::format("the box has no extent along {} ({} to {})", axes[a], lo[a], hi[a]));
  }
  // Only an xz tilt is a Lees-Edwards box with x = flow and z = gradient.
  if (xy != 0 || yz != 0)
    in_.fail(
        fmt::format("box tilt xy = {}, yz = {}: only an xz tilt (shear along x, gradient z) is supported", xy, yz));
  double off = std::fmod(xz, f.snap.L[0]);
  if (off < 0) off += f.snap.L[0];
  if (off >= f.snap.L[0]) off = 0;
  f.snap.le_offset = off;
}

void DumpReader::read_atoms(DumpFrame& f, std::int64_t natoms, std::size_t header_line) {
  split_ws(line_, tok_);
  const std::vector<std::string> cols(tok_.begin() + 2, tok_.end());
  const int c_id = find_col(cols, {"id"});
  if (c_id < 0) in_.fail("the ATOMS columns have no 'id'");
  const int c_type = find_col(cols, {"type"});
  int c[3];
  bool scaled = false;
  // Unwrapped coordinates are fine too: they get wrapped like any other.
  const char* sets[4][3] = {{"x", "y", "z"}, {"xu", "yu", "zu"}, {"xs", "ys", "zs"}, {"xsu", "ysu", "zsu"}};
  int found = -1;
  for (int s = 0; s < 4 && found < 0; ++s) {
    for (int a = 0; a < 3; ++a) c[a] = find_col(cols, {sets[s][a]});
    if (c[0] >= 0 && c[1] >= 0 && c[2] >= 0) found = s;
  }
  if (found < 0) in_.fail("the ATOMS columns have no positions (x y z, xu yu zu, xs ys zs or xsu ysu zsu)");
  scaled = found >= 2;
  const int c_radius = find_col(cols, {"radius"});
  const int c_diameter = c_radius < 0 ? find_col(cols, {"diameter"}) : -1;

  const auto n = static_cast<std::size_t>(natoms);
  // The arrays grow with the lines actually read: a count of 1e15 in a short file is refused as
  // truncated rather than allocated.
  const std::size_t reserve = std::min<std::size_t>(n, std::size_t(1) << 20);
  std::vector<std::int64_t> id;
  std::vector<int> type;
  std::vector<double> x, y, z, r;
  const bool has_r = c_radius >= 0 || c_diameter >= 0;
  for (auto* v : {&x, &y, &z}) v->reserve(reserve);
  id.reserve(reserve);
  if (c_type >= 0) type.reserve(reserve);
  if (has_r) r.reserve(reserve);
  const double* L = f.snap.L;
  const double xy = f.tilt[0], xz = f.tilt[1], yz = f.tilt[2];
  for (std::size_t i = 0; i < n; ++i) {
    if (!in_.next(line_))
      in_.fail_eof(
          fmt::format("truncated frame at timestep {}: 'ITEM: ATOMS' on line {} promises {} atom lines, "
                      "found {}",
                      f.timestep, header_line, n, i));
    split_ws(line_, tok_);
    if (tok_.size() != cols.size()) {
      if (!tok_.empty() && tok_[0] == "ITEM:")
        in_.fail(
            fmt::format("truncated frame at timestep {}: 'ITEM: ATOMS' on line {} promises {} atom lines, "
                        "found {}",
                        f.timestep, header_line, n, i));
      in_.fail(fmt::format("expected {} columns ({}), got {}", cols.size(), fmt::join(cols, " "), tok_.size()));
    }
    id.push_back(in_.to_int(tok_[c_id], "id"));
    if (c_type >= 0) type.push_back(static_cast<int>(in_.to_int(tok_[c_type], "type")));
    const double p0 = in_.to_double(tok_[c[0]], cols[c[0]]);
    const double p1 = in_.to_double(tok_[c[1]], cols[c[1]]);
    const double p2 = in_.to_double(tok_[c[2]], cols[c[2]]);
    double rx, ry, rz;
    if (scaled) {  // fractional coordinates of the (possibly tilted) cell
      rx = p0 * L[0] + p1 * xy + p2 * xz;
      ry = p1 * L[1] + p2 * yz;
      rz = p2 * L[2];
    } else {
      rx = p0 - f.lo[0], ry = p1 - f.lo[1], rz = p2 - f.lo[2];
    }
    wrap_lees_edwards(L, f.snap.le_offset, rx, ry, rz);
    if (!(rx >= 0 && rx < L[0] && ry >= 0 && ry < L[1] && rz >= 0 && rz < L[2]))
      in_.fail(fmt::format("this position cannot be placed in the box of {} x {} x {}", L[0], L[1], L[2]));
    x.push_back(rx), y.push_back(ry), z.push_back(rz);
    if (c_radius >= 0) r.push_back(in_.to_double(tok_[c_radius], "radius"));
    if (c_diameter >= 0) r.push_back(0.5 * in_.to_double(tok_[c_diameter], "diameter"));
  }
  // LAMMPS writes atoms in processor order unless `dump_modify sort id`: sort for stable frames.
  std::vector<std::size_t> p(n);
  std::iota(p.begin(), p.end(), 0);
  std::sort(p.begin(), p.end(), [&](std::size_t a, std::size_t b) { return id[a] < id[b]; });
  for (std::size_t k = 1; k < n; ++k)
    if (id[p[k]] == id[p[k - 1]])
      throw InputError(fmt::format("{}:{}: atom id {} appears twice in the frame at timestep {}", in_.path(),
                                   header_line + 1 + std::max(p[k], p[k - 1]), id[p[k]], f.timestep));
  auto permute = [&](auto& v, auto& out) {
    out.resize(v.size());
    for (std::size_t k = 0; k < v.size(); ++k) out[k] = v[p[k]];
  };
  permute(id, f.id);
  permute(type, f.type);
  permute(x, f.snap.x);
  permute(y, f.snap.y);
  permute(z, f.snap.z);
  permute(r, f.snap.radius);
}

}  // namespace thicken::io
