// LAMMPS data file format: https://docs.lammps.org/read_data.html (atom_style sphere:
// "atom-ID atom-type diameter density x y z", optionally followed by three image flags).
#include "io/lammps_data.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <unordered_map>

#include "engine/errors.hpp"
#include "io/line_reader.hpp"
#include "io/replace_file.hpp"

namespace thicken::io {
namespace {

bool is_section_line(std::string_view l) {
  const auto b = l.find_first_not_of(" \t");
  return b != std::string_view::npos && std::isalpha(static_cast<unsigned char>(l[b]));
}

std::string section_name(std::string_view l) {
  const auto t = split_ws(strip_comment(l));
  std::string name;
  for (auto tok : t) {
    if (!name.empty()) name += ' ';
    name.append(tok);
  }
  return name;
}

// The style hint after '#' in "Atoms # sphere", or "".
std::string style_hint(std::string_view l) {
  const auto h = l.find('#');
  if (h == std::string_view::npos) return "";
  const auto t = split_ws(l.substr(h + 1));
  return t.empty() ? "" : std::string(t[0]);
}

class DataParser {
 public:
  explicit DataParser(const std::string& path) : in_(path) {}

  LammpsData run(bool header_only) {
    read_header();
    if (header_only) return std::move(d_);
    read_sections();
    finish();
    return std::move(d_);
  }

 private:
  LineReader in_;
  LammpsData d_;
  std::string line_;
  bool have_line_ = false;  // line_ holds a section line not yet consumed
  bool seen_atoms_count_ = false, seen_box_[3] = {false, false, false};
  std::vector<std::string_view> tok_;

  void read_header() {
    if (!in_.next(line_)) in_.fail_eof("empty file, expected a LAMMPS data file");
    // LAMMPS always skips the first line (a title).
    for_each_data_line([&] {
      if (tok_.size() == 2 && tok_[1] == "atoms") {
        d_.natoms = in_.to_int(tok_[0], "atom count");
        if (d_.natoms < 1) in_.fail(fmt::format("atom count must be >= 1, got {}", d_.natoms));
        seen_atoms_count_ = true;
      } else if (tok_.size() == 4 && (tok_[2] == "xlo" || tok_[2] == "ylo" || tok_[2] == "zlo")) {
        const int a = tok_[2][0] - 'x';
        const std::string hi = std::string(1, tok_[2][0]) + "hi";
        if (tok_[3] != hi) in_.fail(fmt::format("expected '{} {}'", tok_[2], hi));
        d_.lo[a] = in_.to_double(tok_[0], tok_[2]);
        d_.hi[a] = in_.to_double(tok_[1], hi);
        if (!(d_.hi[a] > d_.lo[a])) in_.fail(fmt::format("box: {} must be larger than {}", hi, tok_[2]));
        seen_box_[a] = true;
      } else if (tok_.size() == 6 && tok_[3] == "xy" && tok_[4] == "xz" && tok_[5] == "yz") {
        d_.triclinic = true;
        d_.xy = in_.to_double(tok_[0], "xy");
        d_.xz = in_.to_double(tok_[1], "xz");
        d_.yz = in_.to_double(tok_[2], "yz");
      }
      // Other header keywords (atom types, bonds, ellipsoids, ...) do not concern atom_style sphere.
    });
    if (!seen_atoms_count_) in_.fail_eof("the header has no 'N atoms' line");
    for (int a = 0; a < 3; ++a)
      if (!seen_box_[a]) in_.fail_eof(fmt::format("the header has no '{0}lo {0}hi' line", char('x' + a)));
  }

  // Data lines of the current section, until the next section line or the end of the file.
  template <class F>
  std::size_t for_each_data_line(F&& f) {
    std::size_t n = 0;
    have_line_ = false;
    while (in_.next(line_)) {
      if (is_section_line(line_)) {
        have_line_ = true;
        break;
      }
      split_ws(strip_comment(line_), tok_);
      if (tok_.empty()) continue;
      f();
      ++n;
    }
    return n;
  }

  void read_sections() {
    bool atoms = false;
    std::unordered_map<std::int64_t, std::size_t> index;  // id -> row, for Velocities
    while (have_line_) {
      const std::string name = section_name(line_);
      const std::size_t header_line = in_.line_no();
      if (name == "Atoms") {
        if (atoms) in_.fail("a second Atoms section");
        const std::string hint = style_hint(line_);
        if (!hint.empty() && hint != "sphere")
          in_.fail(fmt::format("Atoms section is atom_style '{}'; thicken reads atom_style sphere", hint));
        atoms = true;
        const std::size_t n = for_each_data_line([&] { atom_line(index); });
        if (static_cast<std::int64_t>(n) != d_.natoms)
          throw InputError(fmt::format("{}:{}: the Atoms section has {} lines but the header says {} atoms", in_.path(),
                                       header_line, n, d_.natoms));
      } else if (name == "Velocities") {
        if (!atoms) in_.fail("a Velocities section before the Atoms section");
        d_.has_velocities = true;
        for (auto* v : {&d_.vx, &d_.vy, &d_.vz, &d_.wx, &d_.wy, &d_.wz}) v->assign(d_.id.size(), 0.0);
        std::vector<bool> seen(d_.id.size(), false);
        const std::size_t n = for_each_data_line([&] { velocity_line(index, seen); });
        if (n != d_.id.size())
          throw InputError(fmt::format("{}:{}: the Velocities section has {} lines for {} atoms", in_.path(),
                                       header_line, n, d_.id.size()));
      } else {
        for_each_data_line([] {});  // Masses, Pair Coeffs, ...: nothing thicken uses
      }
    }
    if (!atoms) in_.fail_eof("no Atoms section");
  }

  void atom_line(std::unordered_map<std::int64_t, std::size_t>& index) {
    if (tok_.size() != 7 && tok_.size() != 10)
      in_.fail(
          fmt::format("expected 7 or 10 columns (id type diameter density x y z [ix iy iz]) for "
                      "atom_style sphere, got {}",
                      tok_.size()));
    const std::int64_t id = in_.to_int(tok_[0], "atom id");
    if (!index.emplace(id, d_.id.size()).second) in_.fail(fmt::format("atom id {} appears twice", id));
    d_.id.push_back(id);
    d_.type.push_back(static_cast<int>(in_.to_int(tok_[1], "atom type")));
    const double diam = in_.to_double(tok_[2], "diameter");
    if (!(diam > 0)) in_.fail(fmt::format("diameter must be > 0, got {}", diam));
    d_.diameter.push_back(diam);
    d_.density.push_back(in_.to_double(tok_[3], "density"));
    d_.x.push_back(in_.to_double(tok_[4], "x"));
    d_.y.push_back(in_.to_double(tok_[5], "y"));
    d_.z.push_back(in_.to_double(tok_[6], "z"));
    // LAMMPS refuses atoms outside the box too; within one box length is kept for round-off and
    // writers that do not wrap.
    for (int a = 0; a < 3; ++a) {
      const double v = (a == 0 ? d_.x : a == 1 ? d_.y : d_.z).back(), L = d_.hi[a] - d_.lo[a];
      if (v < d_.lo[a] - L || v > d_.hi[a] + L)
        in_.fail(fmt::format("atom id {}: {} = {} lies outside the box [{}, {}] (by more than a box length)", id,
                             char('x' + a), v, d_.lo[a], d_.hi[a]));
    }
    const bool img = tok_.size() == 10;
    d_.ix.push_back(img ? static_cast<int>(in_.to_int(tok_[7], "ix")) : 0);
    d_.iy.push_back(img ? static_cast<int>(in_.to_int(tok_[8], "iy")) : 0);
    d_.iz.push_back(img ? static_cast<int>(in_.to_int(tok_[9], "iz")) : 0);
  }

  void velocity_line(const std::unordered_map<std::int64_t, std::size_t>& index, std::vector<bool>& seen) {
    if (tok_.size() != 7)
      in_.fail(fmt::format("expected 7 columns (id vx vy vz wx wy wz) for atom_style sphere, got {}", tok_.size()));
    const std::int64_t id = in_.to_int(tok_[0], "atom id");
    const auto it = index.find(id);
    if (it == index.end()) in_.fail(fmt::format("velocity for atom id {} which is not in the Atoms section", id));
    if (seen[it->second]) in_.fail(fmt::format("velocity for atom id {} given twice", id));
    seen[it->second] = true;
    const char* names[6] = {"vx", "vy", "vz", "wx", "wy", "wz"};
    std::vector<double>* cols[6] = {&d_.vx, &d_.vy, &d_.vz, &d_.wx, &d_.wy, &d_.wz};
    for (int c = 0; c < 6; ++c) (*cols[c])[it->second] = in_.to_double(tok_[1 + c], names[c]);
  }

  // Sort every per-atom array by id.
  void finish() {
    std::vector<std::size_t> p(d_.id.size());
    std::iota(p.begin(), p.end(), 0);
    std::sort(p.begin(), p.end(), [&](std::size_t a, std::size_t b) { return d_.id[a] < d_.id[b]; });
    auto permute = [&](auto& v) {
      if (v.empty()) return;
      std::remove_reference_t<decltype(v)> out(v.size());
      for (std::size_t i = 0; i < p.size(); ++i) out[i] = v[p[i]];
      v = std::move(out);
    };
    permute(d_.id), permute(d_.type), permute(d_.diameter), permute(d_.density);
    permute(d_.x), permute(d_.y), permute(d_.z), permute(d_.ix), permute(d_.iy), permute(d_.iz);
    permute(d_.vx), permute(d_.vy), permute(d_.vz), permute(d_.wx), permute(d_.wy), permute(d_.wz);
  }
};

}  // namespace

LammpsData read_lammps_data(const std::string& path) { return DataParser(path).run(false); }

void write_lammps_data(const std::string& path, const std::vector<double>& x, const std::vector<double>& y,
                       const std::vector<double>& z, const double L[3], const std::string& title,
                       const LammpsVelocities* v) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    if (!out) throw InputError(fmt::format("{}: cannot write the data file", path));
    out << title << "\n\n" << x.size() << " atoms\n1 atom types\n\n";
    out << fmt::format("0 {:.17g} xlo xhi\n0 {:.17g} ylo yhi\n0 {:.17g} zlo zhi\n\nAtoms # sphere\n\n", L[0], L[1],
                       L[2]);
    for (std::size_t i = 0; i < x.size(); ++i)
      out << fmt::format("{} 1 1 1.909859317102744 {:.17g} {:.17g} {:.17g} 0 0 0\n", i + 1, x[i], y[i], z[i]);
    if (v) {
      out << "\nVelocities\n\n";
      for (std::size_t i = 0; i < x.size(); ++i)
        out << fmt::format("{} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g}\n", i + 1, v->vx[i], v->vy[i], v->vz[i],
                           v->wx[i], v->wy[i], v->wz[i]);
    }
    if (!out) throw InputError(fmt::format("{}: writing the data file failed", path));
  }
  if (const auto ec = replace_file(tmp, path))
    throw InputError(fmt::format("{}: cannot write the data file: {}", path, ec.message()));
}
LammpsData read_lammps_data_header(const std::string& path) { return DataParser(path).run(true); }

}  // namespace thicken::io
