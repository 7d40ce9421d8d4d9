#include "apps/ovito_frame.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "analysis/clusters.hpp"
#include "analysis/contact_graph.hpp"
#include "analysis/membership.hpp"
#include "analysis/slab_percolation.hpp"
#include "engine/errors.hpp"
#include "io/lammps_dump.hpp"
#include "io/message_text.hpp"
#include "io/output_lock.hpp"
#include "io/output_path.hpp"
#include "io/trajectory.hpp"

namespace thicken::app {

OvitoFrameWritten write_ovito_frame(const OvitoFrameOptions& o) {
  if (o.k < 0 || o.k > 12) throw InputError(fmt::format("--k {}: k must be 0 .. 12 (contacts per particle)", o.k));
  if (!(o.slab_width > 0 && std::isfinite(o.slab_width)))
    throw InputError(fmt::format("--slab-width {}: must be a finite number > 0", o.slab_width));
  // -o is a prefix of two files: it must name a file (not "" or "dir/", which make hidden ".dump" files).
  if (o.output.empty() || o.output.back() == '/' || std::filesystem::path(o.output).filename() == "." ||
      std::filesystem::path(o.output).filename() == "..")
    throw InputError(fmt::format("-o '{}': the prefix of PREFIX.dump and PREFIX.bonds.dump must end in a file name",
                                 io::clip(o.output)));
  // A prefix that is itself a device or a folder (-o /dev/null) would put the dumps beside it, in /dev.
  std::error_code ec;
  if (std::filesystem::exists(o.output, ec) && !std::filesystem::is_regular_file(o.output, ec))
    throw InputError(
        fmt::format("-o {}: is not a regular file (a device or a folder); give the prefix of the dumps "
                    "as a file name",
                    io::clip(o.output)));
  OvitoFrameWritten out;
  out.atoms = o.output + ".dump";
  out.bonds = o.output + ".bonds.dump";
  for (const auto& path : {out.atoms, out.bonds}) {
    io::check_output_path(path, "-o");
    io::check_not_an_input(path, "-o", {o.file});
  }
  const io::TrajectoryFrame f = io::read_trajectory_frame(o.file, o.frame);
  const std::size_t n = f.snap.size();

  // The paper's pipeline for one k (analysis/): contact graph, k-neighbour mask, clusters, slabs.
  const analysis::ContactGraph g = analysis::build_contact_graph(f.snap);
  std::vector<std::uint8_t> member;
  analysis::kneighbour_mask(g, o.k, member);
  const analysis::ClusterSet cs = analysis::find_clusters(g, member);
  analysis::SlabIndex slabs;
  try {
    analysis::build_slab_index(g, o.slab_width, slabs);
  } catch (const std::invalid_argument& e) {  // bad input (exit 2), as analyze --slab-width says it
    throw InputError(fmt::format("--slab-width {}: {}", o.slab_width, e.what()));
  }
  std::vector<std::uint8_t> axes;
  analysis::SlabWorkspace work;
  analysis::slab_percolation(cs, slabs, axes, work);

  // Columns: degree, cluster (-1 outside), percolating axes of its cluster (bits x y z), velocity,
  // image, stress (virial per particle; stress_local = virial / particle volume, the figure's colour).
  std::vector<double> degree(n), cluster(n), perc(n), v[3], im[3], w[6], local_xz(n);
  const double volume = M_PI / 6.0;  // d = 1
  const bool has_v = f.velocity.size() == 3 * n, has_i = f.image.size() == 3 * n, has_w = f.virial.size() == 6 * n;
  // A particle in contact carries the contact's virial: six zeros there are data a disk lost.
  for (std::size_t i = 0; has_w && i < n; ++i)
    if (g.degree(i) > 0 &&
        std::all_of(f.virial.begin() + 6 * i, f.virial.begin() + 6 * i + 6, [](double c) { return c == 0; }))
      throw InputError(
          fmt::format("{}: /particles/all/virial/value: --frame {}: particle {} touches {} others but its "
                      "virial is 0 (a damaged file?)",
                      o.file, o.frame, i, g.degree(i)));
  for (int d = 0; d < 3; ++d) v[d].assign(n, 0.0), im[d].assign(n, 0.0);
  for (int c = 0; c < 6; ++c) w[c].assign(n, NAN);
  // The dump's box has the tilt in [-Lx/2, Lx/2) (io/lammps_dump_write.cpp): when that is
  // le_offset - Lx its third edge is c - a, so an image of iz c is one of iz (c - a) + iz a.
  double tilt = std::fmod(f.snap.le_offset, f.snap.L[0]);
  if (tilt < 0) tilt += f.snap.L[0];
  const bool tilt_shifted = tilt >= 0.5 * f.snap.L[0];
  std::size_t members = 0;
  for (std::size_t i = 0; i < n; ++i) {
    degree[i] = g.degree(i);
    const std::int32_t c = cs.label[i];
    cluster[i] = c;
    perc[i] = c >= 0 ? axes[c] : 0;
    members += c >= 0;
    for (int d = 0; d < 3; ++d) {
      if (has_v) v[d][i] = f.velocity[3 * i + d];
      if (has_i) im[d][i] = static_cast<double>(f.image[3 * i + d]);
    }
    if (has_i && tilt_shifted) im[0][i] += im[2][i];
    if (has_w)
      for (int c6 = 0; c6 < 6; ++c6) w[c6][i] = f.virial[6 * i + c6];
    local_xz[i] = has_w ? f.virial[6 * i + 4] / volume : NAN;
  }
  const std::vector<io::DumpColumn> columns = {
      {"vx", &v[0]},          {"vy", &v[1]},          {"vz", &v[2]},          {"ix", &im[0]},
      {"iy", &im[1]},         {"iz", &im[2]},         {"degree", &degree},    {"cluster", &cluster},
      {"percolating", &perc}, {"c_virial[1]", &w[0]}, {"c_virial[2]", &w[1]}, {"c_virial[3]", &w[2]},
      {"c_virial[4]", &w[3]}, {"c_virial[5]", &w[4]}, {"c_virial[6]", &w[5]}, {"sigma_xz_local", &local_xz}};
  // Never files another command is writing.
  const io::OutputLock atoms_lock(out.atoms, "export"), bonds_lock(out.bonds, "export");
  std::vector<std::int64_t> ids(n);
  for (std::size_t i = 0; i < n; ++i) ids[i] = static_cast<std::int64_t>(i + 1);  // tag + 1
  std::vector<int> types(n);
  for (std::size_t i = 0; i < n; ++i) types[i] = member[i] ? 2 : 1;  // 2: a k-neighbour particle
  {
    io::DumpWriter atoms(out.atoms);
    atoms.write(f.snap, f.step, &ids, &types, columns);
    atoms.flush();
  }
  // Each contact once (i < j): batom1 batom2 (ids) and whether both ends are k-neighbour particles
  // (the k-network's bonds).
  std::vector<double> rows;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::int64_t e = g.offset[i]; e < g.offset[i + 1]; ++e) {
      const std::int32_t j = g.neighbour[e];
      if (static_cast<std::size_t>(j) <= i) continue;
      const bool kbond = member[i] && member[j];
      rows.insert(rows.end(), {double(i + 1), double(j + 1), kbond ? 1.0 : 0.0});
    }
  }
  {
    io::DumpWriter bonds(out.bonds);
    bonds.write_local(f.snap, f.step, {"batom1", "batom2", "k_bond"}, rows);
    bonds.flush();
  }
  out.particles = n;
  out.contacts = g.n_contacts();
  out.members = members;
  out.clusters = cs.n_clusters();
  out.percolating = std::any_of(axes.begin(), axes.end(), [](std::uint8_t a) { return a != 0; });
  out.strain = f.snap.strain;
  return out;
}

}  // namespace thicken::app
