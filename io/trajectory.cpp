#include "io/trajectory.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/errors.hpp"
#include "io/coincident.hpp"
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
  box.set_attr("lees_edwards",
               "edges/value holds the box vectors a = (Lx,0,0), b = (0,Ly,0), "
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
  images_ = ImageTracker(n);

  // A resumed run: the images go on from the last frame kept.
  const std::size_t rows = position_.value.rows();
  if (rows > 0) {
    const auto pos = position_.value.read_rows<double>(rows - 1, 1);
    images_.image = image_.value.read_rows<std::int64_t>(rows - 1, 1);
    images_.last_strain = strain_.value.read_rows<double>(rows - 1, 1).at(0);
    images_.last_offset = offset_.value.read_rows<double>(rows - 1, 1).at(0);
    images_.last_x.resize(n), images_.last_y.resize(n), images_.last_z.resize(n);
    for (std::size_t i = 0; i < n; ++i)
      images_.last_x[i] = pos[3 * i], images_.last_y[i] = pos[3 * i + 1], images_.last_z[i] = pos[3 * i + 2];
    images_.has_last = true;
  }
}

void ImageTracker::advance(const analysis::Snapshot& s) {
  // Between frames a particle moves much less than half a box apart from the affine flow: a jump of
  // about a box edge in y or z is a crossing. In x the unwrapped position follows the flow at the
  // particle's unwrapped height; the image is the whole number of Lx that keeps it closest to that.
  const double Lx = s.L[0], Ly = s.L[1], Lz = s.L[2];
  if (has_last) {
    const double dstrain = s.strain - last_strain;
    for (std::size_t i = 0; i < s.size(); ++i) {
      std::int64_t* im = &image[3 * i];
      const double zu_old = last_z[i] + double(im[2]) * Lz;
      const double xu_old = last_x[i] + double(im[0]) * Lx + double(im[2]) * last_offset;
      im[1] -= std::llround((s.y[i] - last_y[i]) / Ly);
      im[2] -= std::llround((s.z[i] - last_z[i]) / Lz);
      const double zu_new = s.z[i] + double(im[2]) * Lz;
      const double predicted = xu_old + dstrain * 0.5 * (zu_old + zu_new);
      im[0] = std::llround((predicted - (s.x[i] + double(im[2]) * s.le_offset)) / Lx);
    }
  }
  last_x = s.x, last_y = s.y, last_z = s.z;
  last_strain = s.strain, last_offset = s.le_offset;
  has_last = true;
}

void TrajectoryWriter::append_time(Element& e, std::int64_t step, double time) {
  e.step.append<std::int64_t>({step});
  e.time.append(time);
}

void TrajectoryWriter::append(const analysis::Snapshot& s, std::int64_t step, const std::vector<double>& velocity,
                              const std::vector<double>* virial) {
  images_.advance(s);
  for (std::size_t i = 0; i < n_; ++i) row_[3 * i] = s.x[i], row_[3 * i + 1] = s.y[i], row_[3 * i + 2] = s.z[i];
  position_.value.append(std::span<const double>(row_.data(), 3 * n_));
  velocity_.value.append(velocity);
  image_.value.append(images_.image);
  if (virial) {
    virial_.value.append(*virial);
  } else {
    std::fill(row_.begin(), row_.end(), std::numeric_limits<double>::quiet_NaN());
    virial_.value.append(row_);
  }
  edges_.value.append<double>({s.L[0], 0, 0, 0, s.L[1], 0, s.le_offset, 0, s.L[2]});
  strain_.value.append(s.strain);
  offset_.value.append(s.le_offset);
  for (Element* e : {&position_, &velocity_, &image_, &virial_, &edges_, &strain_, &offset_})
    append_time(*e, step, s.time);
}

namespace {

struct Layout {
  h5::File file;
  std::size_t frames = 0, n = 0;
};

Layout open_layout(const std::string& path) {
  Layout l{h5::File::open(path)};
  if (!l.file.exists(kPosition))
    throw InputError(
        fmt::format("{}: /{}: no trajectory in this file (run with output.trajectory_every > 0)", path, kPosition));
  const auto pos = l.file.open_dataset(kPosition);
  const auto d = pos.dims();
  if (d.size() != 3 || d[2] != 3)
    throw InputError(fmt::format("{}: /{}: expected frames x N x 3 (H5MD), found rank {}", path, kPosition, d.size()));
  l.frames = d[0], l.n = d[1];
  // The dataset's shape is only a header: refuse one that cannot fit (read, then copied into
  // snapshots) before allocating it.
  const double need = 2.0 * 8.0 * double(l.frames) * double(l.n) * 3.0;
  if (const double avail = mem_available(); avail > 0 && need > avail)
    throw InputError(
        fmt::format("{}: /{}: {} frames x {} particles need about {:.3g} GB, but only {:.3g} GB is "
                    "available",
                    path, kPosition, l.frames, l.n, need / 1e9, avail / 1e9));
  for (const char* name : {"observables/strain/value", "observables/le_offset/value", "particles/all/position/time",
                           "particles/all/position/step", "particles/all/box/edges/value"}) {
    if (!l.file.exists(name)) throw InputError(fmt::format("{}: /{}: missing from the trajectory", path, name));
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

// Where each frame stands in the run: its step, time, strain, Lees-Edwards offset and box vectors
// (a few values a frame, read whole).
struct Clock {
  std::vector<std::int64_t> step;
  std::vector<double> time, strain, offset, edges;  // edges: 9 a frame, the vectors a, b, c
};

Clock read_clock(const Layout& l) {
  Clock c;
  c.step = l.file.read<std::int64_t>("particles/all/position/step");
  c.time = l.file.read<double>("particles/all/position/time");
  c.strain = l.file.read<double>("observables/strain/value");
  c.offset = l.file.read<double>("observables/le_offset/value");
  c.edges = l.file.read<double>("particles/all/box/edges/value");
  return c;
}

// The frames of a run follow each other: steps and times increase, the strain never decreases, each
// box is a = (Lx,0,0), b = (0,Ly,0), c = (offset,0,Lz) with the frame's offset, and the offset is
// that of the frame's strain (strain Lz mod Lx). Part of a file a disk lost (zeros, or other data)
// breaks one of these even where each value is a plausible number.
void check_clock(const std::string& path, const Clock& c) {
  auto bad = [&](std::size_t k, const char* dataset, const std::string& what) {
    throw InputError(fmt::format("{}: /{}: frame {}: {} (a damaged file?)", path, dataset, k, what));
  };
  constexpr const char* kEdges = "particles/all/box/edges/value";
  for (std::size_t k = 0; k < c.step.size(); ++k) {
    const double* e = &c.edges[9 * k];
    for (int d = 0; d < 3; ++d)
      if (!(e[4 * d] > 0 && std::isfinite(e[4 * d])))
        bad(k, kEdges, fmt::format("box edge {} is not a positive number", e[4 * d]));
    if (e[1] != 0 || e[2] != 0 || e[3] != 0 || e[5] != 0 || e[7] != 0)
      bad(k, kEdges, "the box vectors are not a = (Lx,0,0), b = (0,Ly,0), c = (offset,0,Lz)");
    const double Lx = e[0], Lz = e[8], tol = 1e-9 * Lx;
    if (!std::isfinite(c.strain[k]))
      bad(k, "observables/strain/value", fmt::format("strain {} is not a finite number", c.strain[k]));
    if (!std::isfinite(c.time[k]))
      bad(k, "particles/all/position/time", fmt::format("time {} is not a finite number", c.time[k]));
    if (!std::isfinite(c.offset[k]) || std::abs(e[6] - c.offset[k]) > tol)
      bad(k, "observables/le_offset/value", fmt::format("offset {} is not the box's tilt {}", c.offset[k], e[6]));
    const double apart = std::abs(std::fmod(c.strain[k] * Lz, Lx) - c.offset[k]);
    if (std::min(apart, std::abs(apart - Lx)) > tol)
      bad(k, "observables/le_offset/value",
          fmt::format("offset {} is not that of strain {} (strain Lz mod Lx = {})", c.offset[k], c.strain[k],
                      std::fmod(c.strain[k] * Lz, Lx)));
    if (k == 0) continue;
    if (c.step[k] <= c.step[k - 1])
      bad(k, "particles/all/position/step",
          fmt::format("step {} after step {}: frames go forward", c.step[k], c.step[k - 1]));
    if (!(c.time[k] > c.time[k - 1]))
      bad(k, "particles/all/position/time",
          fmt::format("time {} after time {}: frames go forward", c.time[k], c.time[k - 1]));
    if (c.strain[k] < c.strain[k - 1])
      bad(k, "observables/strain/value",
          fmt::format("strain {} after strain {}: it never decreases", c.strain[k], c.strain[k - 1]));
  }
}

// thicken writes positions wrapped into the box: a frame with one beyond it (1e300) is damaged,
// and its images, counted from it, would overflow.
void check_in_box(const std::string& path, std::size_t k, const analysis::Snapshot& s) {
  const double tol = 1e-9 * std::max({s.L[0], s.L[1], s.L[2]});
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double x = s.x[i], y = s.y[i], z = s.z[i];
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
      throw InputError(fmt::format("{}: /{}: frame {}: particle {} has a non-finite position", path, kPosition, k, i));
    if (!(x >= -tol && x < s.L[0] + tol && y >= -tol && y < s.L[1] + tol && z >= -tol && z < s.L[2] + tol))
      throw InputError(fmt::format(
          "{}: /{}: frame {}: particle {} at ({}, {}, {}) is outside the box {} x {} x {}, into which positions are "
          "written (a damaged file?)",
          path, kPosition, k, i, x, y, z, s.L[0], s.L[1], s.L[2]));
  }
}

// The analyses index cells by position: a frame they cannot place stops here, naming it, and so
// does one with two particles at one position (zeros where a disk lost the data).
void check_frame(const std::string& path, std::size_t k, analysis::Snapshot& s) {
  auto bad = [&](const std::string& what) {
    throw InputError(fmt::format("{}: /{}: frame {}: {}", path, kPosition, k, what));
  };
  s.le_offset -= s.L[0] * std::floor(s.le_offset / s.L[0]);  // into [0, Lx), as written
  if (!(s.le_offset < s.L[0])) s.le_offset = 0;
  check_in_box(path, k, s);
  for (std::size_t i = 0; i < s.size(); ++i) {
    double x = s.x[i], y = s.y[i], z = s.z[i];
    wrap_lees_edwards(s.L, s.le_offset, x, y, z);  // a no-op on what thicken writes
    if (!(x >= 0 && x < s.L[0] && y >= 0 && y < s.L[1] && z >= 0 && z < s.L[2]))
      bad(fmt::format("particle {} cannot be placed in a box of {} x {} x {}", i, s.L[0], s.L[1], s.L[2]));
    s.x[i] = x, s.y[i] = y, s.z[i] = z;
  }
  if (const auto same = coincident_particles(s.x, s.y, s.z))
    bad(fmt::format("particles {} and {} are both at ({}, {}, {}): no run puts two centres together (a damaged file?)",
                    same->first, same->second, s.x[same->first], s.y[same->first], s.z[same->first]));
}

// The images stored for frames 0 .. last against those the frames' positions give, one after the
// other from 0 (ImageTracker, as the writer made them): zeros where a disk lost them differ.
void check_images(const std::string& path, const Layout& l, const Clock& c, std::size_t last) {
  if (!l.file.exists("particles/all/image/value")) return;
  const auto pos = l.file.open_dataset(kPosition).read_rows<double>(0, last + 1);
  const auto stored = l.file.open_dataset("particles/all/image/value").read_rows<std::int64_t>(0, last + 1);
  ImageTracker images(l.n);
  analysis::Snapshot s;
  for (std::size_t k = 0; k <= last; ++k) {
    fill(s, std::vector<double>(pos.begin() + 3 * l.n * k, pos.begin() + 3 * l.n * (k + 1)), l.n,
         std::vector<double>(c.edges.begin() + 9 * k, c.edges.begin() + 9 * (k + 1)));
    s.strain = c.strain[k], s.le_offset = c.offset[k];
    check_in_box(path, k, s);
    images.advance(s);
    for (std::size_t i = 0; i < 3 * l.n; ++i)
      if (stored[3 * l.n * k + i] != images.image[i])
        throw InputError(
            fmt::format("{}: /particles/all/image/value: frame {}: particle {} has image {} along {}, but its "
                        "positions frame after frame give {} (a damaged file?)",
                        path, k, i / 3, stored[3 * l.n * k + i], "xyz"[i % 3], images.image[i]));
  }
}

}  // namespace

std::size_t trajectory_frames(const std::string& path) { return open_layout(path).frames; }

std::vector<analysis::Snapshot> read_trajectory(const std::string& path) {
  const Layout l = open_layout(path);
  const Clock c = read_clock(l);
  check_clock(path, c);
  const auto pos = l.file.open_dataset(kPosition).read<double>();
  std::vector<analysis::Snapshot> out(l.frames);
  for (std::size_t k = 0; k < l.frames; ++k) {
    auto& s = out[k];
    s.strain = c.strain[k], s.time = c.time[k], s.le_offset = c.offset[k];
    fill(s, std::vector<double>(pos.begin() + 3 * l.n * k, pos.begin() + 3 * l.n * (k + 1)), l.n,
         std::vector<double>(c.edges.begin() + 9 * k, c.edges.begin() + 9 * (k + 1)));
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
  const Clock c = read_clock(l);  // every frame's: a damaged end shows in them
  check_clock(path, c);
  const auto row = [&](const char* name) { return l.file.open_dataset(name).read_rows<double>(u, 1); };
  TrajectoryFrame f;
  fill(f.snap, row(kPosition), l.n, std::vector<double>(c.edges.begin() + 9 * u, c.edges.begin() + 9 * (u + 1)));
  f.snap.strain = c.strain[u], f.snap.le_offset = c.offset[u], f.snap.time = c.time[u];
  check_frame(path, u, f.snap);
  f.step = c.step[u];
  if (l.file.exists("particles/all/velocity/value")) f.velocity = row("particles/all/velocity/value");
  // Under shear a velocity is the flow's rate z plus noise: never exactly (0, 0, 0), which zeros
  // where a disk lost the data are.
  for (std::size_t i = 0; i + 2 < f.velocity.size(); i += 3) {
    const double* v = &f.velocity[i];
    if (!std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2]) ||
        (f.snap.strain != 0 && v[0] == 0 && v[1] == 0 && v[2] == 0))
      throw InputError(
          fmt::format("{}: /particles/all/velocity/value: frame {}: particle {} has velocity ({}, {}, {}) "
                      "in a sheared frame (a damaged file?)",
                      path, u, i / 3, v[0], v[1], v[2]));
  }
  check_images(path, l, c, u);
  if (l.file.exists("particles/all/image/value"))
    f.image = l.file.open_dataset("particles/all/image/value").read_rows<std::int64_t>(u, 1);
  if (l.file.exists("particles/all/virial/value")) f.virial = row("particles/all/virial/value");
  for (std::size_t i = 0; i < f.virial.size(); ++i)  // exported as each particle's stress
    if (!std::isfinite(f.virial[i]))
      throw InputError(
          fmt::format("{}: /particles/all/virial/value: frame {}: particle {} has the virial component {} "
                      "{}, not a finite number (a damaged file?)",
                      path, u, i / 6, i % 6, f.virial[i]));
  return f;
}

}  // namespace thicken::io
