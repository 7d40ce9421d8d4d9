#include "io/trajectory.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>

#include "engine/errors.hpp"
#include "io/lammps_dump.hpp"
#include "io/output_path.hpp"

namespace thicken::io {

namespace {
constexpr const char* kPosition = "particles/all/position/value";
}

TrajectoryWriter::Element TrajectoryWriter::element(h5::Group& g, const std::string& name, h5::Type type,
                                                    const std::vector<std::size_t>& shape) {
  Element e;
  auto grp = g.group(name);
  e.value = grp.exists("value") ? grp.open_dataset("value") : grp.create_frames("value", type, shape);
  e.step = grp.dataset<std::int64_t>("step");
  e.time = grp.dataset<double>("time");
  return e;
}

TrajectoryWriter::TrajectoryWriter(h5::File& file, std::size_t n, const std::string& creator_version) : n_(n) {
  auto h5md = file.group("h5md");
  h5md.set_attr("version", std::vector<std::int64_t>{1, 1});
  h5md.group("author").set_attr("name", "thicken");
  auto creator = h5md.group("creator");
  creator.set_attr("name", "thicken");
  creator.set_attr("version", creator_version);

  auto all = file.group("particles/all");
  auto box = all.group("box");
  box.set_attr("dimension", std::int64_t{3});
  box.set_attr("boundary", std::vector<std::string>{"periodic", "periodic", "periodic"});
  box.set_attr("lees_edwards", "edges/value holds the box vectors a = (Lx,0,0), b = (0,Ly,0), "
                               "c = (le_offset,0,Lz): the image above (z + Lz) is shifted by le_offset in x");
  edges_ = element(box, "edges", h5::Type::Double, {3, 3});
  position_ = element(all, "position", h5::Type::Double, {n, 3});
  position_.value.set_attr("definition", "wrapped into [0, L) the Lees-Edwards way; tag order");
  velocity_ = element(all, "velocity", h5::Type::Double, {n, 3});
  velocity_.value.set_attr("definition", "lab-frame velocities (the imposed flow is rate * z in x)");
  image_ = element(all, "image", h5::Type::Int64, {n, 3});
  image_.value.set_attr("definition", "unwrapped = position + image[0] a + image[1] b + image[2] c (box/edges)");
  virial_ = element(all, "virial", h5::Type::Double, {n, 6});
  virial_.value.set_attr("components", "xx yy zz xy xz yz");
  virial_.value.set_attr("definition",
                         "per particle: half the virial sym(dr (x) F) of each of its pairs, all pair terms "
                         "(contact, friction, lubrication, pair noise); sum / volume = the pair stress of the "
                         "frame's step (its symmetric part: validation.unsymmetrised_xz is not applied); no "
                         "kinetic part; NaN when the step made none (the overdamped midpoint scheme)");
  auto obs = file.group("observables");
  strain_ = element(obs, "strain", h5::Type::Double, {});
  offset_ = element(obs, "le_offset", h5::Type::Double, {});
  offset_.value.set_attr("definition", "x shift of the image above (z + Lz), in [0, Lx)");
  row_.resize(6 * n);
  image_now_.assign(3 * n, 0);

  // A resumed run: the images go on from the last frame kept.
  const std::size_t rows = position_.value.rows();
  if (rows > 0) {
    const auto pos = position_.value.read_rows<double>(rows - 1, 1);
    image_now_ = image_.value.read_rows<std::int64_t>(rows - 1, 1);
    last_strain_ = strain_.value.read_rows<double>(rows - 1, 1).at(0);
    last_offset_ = offset_.value.read_rows<double>(rows - 1, 1).at(0);
    last_x_.resize(n), last_y_.resize(n), last_z_.resize(n);
    for (std::size_t i = 0; i < n; ++i) last_x_[i] = pos[3 * i], last_y_[i] = pos[3 * i + 1], last_z_[i] = pos[3 * i + 2];
    has_last_ = true;
  }
}

void TrajectoryWriter::advance_images(const analysis::Snapshot& s) {
  // Between frames a particle moves much less than half a box apart from the affine flow: a jump of
  // about a box edge in y or z is a crossing. In x the unwrapped position follows the flow at the
  // particle's unwrapped height; the image is the whole number of Lx that keeps it closest to that.
  const double Lx = s.L[0], Ly = s.L[1], Lz = s.L[2];
  if (has_last_) {
    const double dstrain = s.strain - last_strain_;
    for (std::size_t i = 0; i < n_; ++i) {
      std::int64_t* im = &image_now_[3 * i];
      const double zu_old = last_z_[i] + double(im[2]) * Lz;
      const double xu_old = last_x_[i] + double(im[0]) * Lx + double(im[2]) * last_offset_;
      im[1] -= std::llround((s.y[i] - last_y_[i]) / Ly);
      im[2] -= std::llround((s.z[i] - last_z_[i]) / Lz);
      const double zu_new = s.z[i] + double(im[2]) * Lz;
      const double predicted = xu_old + dstrain * 0.5 * (zu_old + zu_new);
      im[0] = std::llround((predicted - (s.x[i] + double(im[2]) * s.le_offset)) / Lx);
    }
  }
  last_x_ = s.x, last_y_ = s.y, last_z_ = s.z;
  last_strain_ = s.strain, last_offset_ = s.le_offset;
  has_last_ = true;
}

void TrajectoryWriter::append_time(Element& e, std::int64_t step, double time) {
  e.step.append<std::int64_t>({step});
  e.time.append(time);
}

void TrajectoryWriter::append(const analysis::Snapshot& s, std::int64_t step, const std::vector<double>& velocity,
                              const std::vector<double>* virial) {
  advance_images(s);
  for (std::size_t i = 0; i < n_; ++i) row_[3 * i] = s.x[i], row_[3 * i + 1] = s.y[i], row_[3 * i + 2] = s.z[i];
  position_.value.append(std::span<const double>(row_.data(), 3 * n_));
  velocity_.value.append(velocity);
  image_.value.append(image_now_);
  if (virial) {
    virial_.value.append(*virial);
  } else {
    std::fill(row_.begin(), row_.end(), std::numeric_limits<double>::quiet_NaN());
    virial_.value.append(row_);
  }
  edges_.value.append<double>({s.L[0], 0, 0, 0, s.L[1], 0, s.le_offset, 0, s.L[2]});
  strain_.value.append(s.strain);
  offset_.value.append(s.le_offset);
  for (Element* e : {&position_, &velocity_, &image_, &virial_, &edges_, &strain_, &offset_}) append_time(*e, step, s.time);
}

namespace {

struct Layout {
  h5::File file;
  std::size_t frames = 0, n = 0;
};

Layout open_layout(const std::string& path) {
  Layout l{h5::File::open(path)};
  if (!l.file.exists(kPosition))
    throw InputError(fmt::format("{}: /{}: no trajectory in this file (run with output.trajectory_every > 0)", path,
                                 kPosition));
  const auto pos = l.file.open_dataset(kPosition);
  const auto d = pos.dims();
  if (d.size() != 3 || d[2] != 3)
    throw InputError(fmt::format("{}: /{}: expected frames x N x 3 (H5MD), found rank {}", path, kPosition, d.size()));
  l.frames = d[0], l.n = d[1];
  // The dataset's shape is only a header: refuse one that cannot fit (read, then copied into
  // snapshots) before allocating it.
  const double need = 2.0 * 8.0 * double(l.frames) * double(l.n) * 3.0;
  if (const double avail = mem_available(); avail > 0 && need > avail)
    throw InputError(fmt::format("{}: /{}: {} frames x {} particles need about {:.3g} GB, but only {:.3g} GB is "
                                 "available",
                                 path, kPosition, l.frames, l.n, need / 1e9, avail / 1e9));
  for (const char* name : {"observables/strain/value", "observables/le_offset/value", "particles/all/position/time",
                           "particles/all/box/edges/value"}) {
    if (!l.file.exists(name))
      throw InputError(fmt::format("{}: /{}: missing from the trajectory", path, name));
    const auto ds = l.file.open_dataset(name);
    if (ds.rows() != l.frames)
      throw InputError(fmt::format("{}: /{}: {} rows for {} frames of positions", path, name, ds.rows(), l.frames));
    const std::size_t want = std::string_view(name).ends_with("edges/value") ? 9 : 1;  // 3 x 3 box vectors
    if (ds.row_size() != want)
      throw InputError(fmt::format("{}: /{}: {} values per frame, expected {}", path, name, ds.row_size(), want));
  }
  return l;
}

void fill(analysis::Snapshot& s, const std::vector<double>& pos, std::size_t n, const std::vector<double>& edges) {
  s.L[0] = edges[0], s.L[1] = edges[4], s.L[2] = edges[8];
  s.x.resize(n), s.y.resize(n), s.z.resize(n);
  for (std::size_t i = 0; i < n; ++i) s.x[i] = pos[3 * i], s.y[i] = pos[3 * i + 1], s.z[i] = pos[3 * i + 2];
}

// The analyses index cells by position: a frame they cannot place stops here, naming it.
void check_frame(const std::string& path, std::size_t k, analysis::Snapshot& s) {
  auto bad = [&](const std::string& what) {
    throw InputError(fmt::format("{}: /particles/all: frame {}: {}", path, k, what));
  };
  for (int d = 0; d < 3; ++d)
    if (!(s.L[d] > 0 && std::isfinite(s.L[d]))) bad(fmt::format("box edge {} is not a positive number", s.L[d]));
  if (!std::isfinite(s.le_offset)) bad("the Lees-Edwards offset is not a finite number");
  s.le_offset -= s.L[0] * std::floor(s.le_offset / s.L[0]);  // into [0, Lx), as written
  if (!(s.le_offset < s.L[0])) s.le_offset = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    double x = s.x[i], y = s.y[i], z = s.z[i];
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) bad(fmt::format("particle {} has a non-finite position", i));
    wrap_lees_edwards(s.L, s.le_offset, x, y, z);  // a no-op on what thicken writes
    if (!(x >= 0 && x < s.L[0] && y >= 0 && y < s.L[1] && z >= 0 && z < s.L[2]))
      bad(fmt::format("particle {} cannot be placed in a box of {} x {} x {}", i, s.L[0], s.L[1], s.L[2]));
    s.x[i] = x, s.y[i] = y, s.z[i] = z;
  }
}

}  // namespace

std::size_t trajectory_frames(const std::string& path) { return open_layout(path).frames; }

std::vector<analysis::Snapshot> read_trajectory(const std::string& path) {
  const Layout l = open_layout(path);
  const auto pos = l.file.open_dataset(kPosition).read<double>();
  const auto time = l.file.read<double>("particles/all/position/time");
  const auto strain = l.file.read<double>("observables/strain/value");
  const auto offset = l.file.read<double>("observables/le_offset/value");
  const auto edges = l.file.read<double>("particles/all/box/edges/value");
  std::vector<analysis::Snapshot> out(l.frames);
  for (std::size_t k = 0; k < l.frames; ++k) {
    auto& s = out[k];
    s.strain = strain[k], s.time = time[k], s.le_offset = offset[k];
    fill(s, std::vector<double>(pos.begin() + 3 * l.n * k, pos.begin() + 3 * l.n * (k + 1)), l.n,
         std::vector<double>(edges.begin() + 9 * k, edges.begin() + 9 * (k + 1)));
    check_frame(path, k, s);
  }
  return out;
}

TrajectoryFrame read_trajectory_frame(const std::string& path, std::int64_t frame) {
  const Layout l = open_layout(path);
  const auto frames = static_cast<std::int64_t>(l.frames);
  const std::int64_t k = frame < 0 ? frames + frame : frame;
  if (k < 0 || k >= frames)
    throw InputError(fmt::format("{}: --frame {}: the trajectory has {} frames (0 .. {}, or -1 for the last)", path,
                                 frame, frames, frames - 1));
  const auto u = static_cast<std::size_t>(k);
  const auto row = [&](const char* name) { return l.file.open_dataset(name).read_rows<double>(u, 1); };
  TrajectoryFrame f;
  fill(f.snap, row(kPosition), l.n, row("particles/all/box/edges/value"));
  f.snap.strain = row("observables/strain/value").at(0);
  f.snap.le_offset = row("observables/le_offset/value").at(0);
  f.snap.time = row("particles/all/position/time").at(0);
  check_frame(path, u, f.snap);
  f.step = l.file.open_dataset("particles/all/position/step").read_rows<std::int64_t>(u, 1).at(0);
  if (l.file.exists("particles/all/velocity/value")) f.velocity = row("particles/all/velocity/value");
  if (l.file.exists("particles/all/image/value"))
    f.image = l.file.open_dataset("particles/all/image/value").read_rows<std::int64_t>(u, 1);
  if (l.file.exists("particles/all/virial/value")) f.virial = row("particles/all/virial/value");
  return f;
}

}  // namespace thicken::io
