#include "io/trajectory.hpp"

#include <fmt/format.h>

#include <cmath>

#include "engine/errors.hpp"
#include "io/lammps_dump.hpp"

namespace thicken::io {

TrajectoryWriter::TrajectoryWriter(h5::File& file, std::size_t n) : n_(n) {
  auto g = file.group("particles/all");
  position_ = g.dataset<double>("position/value", 3 * n);
  position_.set_attr("layout", "frames x 3N: x0 y0 z0 x1 y1 z1 ... in tag order, wrapped into [0, L)");
  step_ = g.dataset<std::int64_t>("position/step");
  time_ = g.dataset<double>("position/time");
  strain_ = g.dataset<double>("position/strain");
  offset_ = g.dataset<double>("box/le_offset");
  offset_.set_attr("definition", "x shift of the image above (z + Lz), in [0, Lx)");
  edges_ = g.dataset<double>("box/edges", 3);
  row_.resize(3 * n);
}

void TrajectoryWriter::append(const analysis::Snapshot& s, std::int64_t step) {
  for (std::size_t i = 0; i < n_; ++i) row_[3 * i] = s.x[i], row_[3 * i + 1] = s.y[i], row_[3 * i + 2] = s.z[i];
  position_.append(row_);
  step_.append<std::int64_t>({step});
  time_.append(s.time);
  strain_.append(s.strain);
  offset_.append(s.le_offset);
  edges_.append<double>({s.L[0], s.L[1], s.L[2]});
}

std::vector<analysis::Snapshot> read_trajectory(const std::string& path) {
  h5::File f = h5::File::open(path);
  if (!f.exists("particles/all/position/value"))
    throw InputError(fmt::format("{}: /particles/all/position/value: no trajectory in this file (run with "
                                 "output.trajectory_every > 0)",
                                 path));
  const auto g = f.open_group("particles/all");
  const auto pos_ds = g.open_dataset("position/value");
  const std::size_t frames = pos_ds.rows(), cols = pos_ds.cols();
  const auto pos = pos_ds.read<double>();
  const auto time = g.read<double>("position/time");
  const auto strain = g.read<double>("position/strain");
  const auto offset = g.read<double>("box/le_offset");
  const auto edges = g.read<double>("box/edges");
  if (cols % 3 != 0 || time.size() != frames || strain.size() != frames || offset.size() != frames ||
      edges.size() != 3 * frames)
    throw InputError(fmt::format("{}: /particles/all: datasets disagree on the number of frames ({} positions, "
                                 "{} times, {} strains, {} offsets, {} boxes)",
                                 path, frames, time.size(), strain.size(), offset.size(), edges.size() / 3));
  std::vector<analysis::Snapshot> out(frames);
  const std::size_t n = cols / 3;
  for (std::size_t k = 0; k < frames; ++k) {
    auto& s = out[k];
    s.strain = strain[k], s.time = time[k], s.le_offset = offset[k];
    for (int d = 0; d < 3; ++d) s.L[d] = edges[3 * k + d];
    // The analyses index cells by position: a frame they cannot place stops here.
    auto bad = [&](const std::string& what) {
      throw InputError(fmt::format("{}: /particles/all: frame {}: {}", path, k, what));
    };
    for (int d = 0; d < 3; ++d)
      if (!(s.L[d] > 0 && std::isfinite(s.L[d]))) bad(fmt::format("box edge {} is not a positive number", s.L[d]));
    if (!std::isfinite(s.le_offset)) bad("the Lees-Edwards offset is not a finite number");
    s.le_offset -= s.L[0] * std::floor(s.le_offset / s.L[0]);  // into [0, Lx), as written
    if (!(s.le_offset < s.L[0])) s.le_offset = 0;
    s.x.resize(n), s.y.resize(n), s.z.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      double x = pos[k * cols + 3 * i], y = pos[k * cols + 3 * i + 1], z = pos[k * cols + 3 * i + 2];
      if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) bad(fmt::format("particle {} has a non-finite position", i));
      wrap_lees_edwards(s.L, s.le_offset, x, y, z);  // a no-op on what thicken writes
      if (!(x >= 0 && x < s.L[0] && y >= 0 && y < s.L[1] && z >= 0 && z < s.L[2]))
        bad(fmt::format("particle {} cannot be placed in a box of {} x {} x {}", i, s.L[0], s.L[1], s.L[2]));
      s.x[i] = x, s.y[i] = y, s.z[i] = z;
    }
  }
  return out;
}

}  // namespace thicken::io
