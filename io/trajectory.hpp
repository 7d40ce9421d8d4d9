#pragma once
// The optional trajectory of a run in its HDF5 file, in the H5MD 1.1 layout (docs/outputs.md):
// /h5md (version, author, creator); /particles/all/{position, velocity, image, virial}, each with
// value (frames x N x 3, or x 6), step and time; /particles/all/box (periodic, 3-D) whose edges are
// the three box vectors per frame, the Lees-Edwards offset as the triclinic edge c = (offset, 0, Lz);
// /observables/{strain, le_offset}. Positions are wrapped; position + image . edges is the unwrapped
// position. MDAnalysis and `thicken analyze` read it.
#include <cstdint>
#include <string>
#include <vector>

#include "analysis/snapshot.hpp"
#include "io/h5.hpp"

namespace thicken::io {

// One frame as the run has it: positions and box in the snapshot; velocities (3N) and per-particle
// pair virials (6N, Simulation::particle_virials), in tag order.
struct TrajectoryFrame {
  analysis::Snapshot snap;
  std::int64_t step = 0;
  std::vector<double> velocity;
  std::vector<std::int64_t> image;  // 3N: box vectors to add to the wrapped position
  std::vector<double> virial;       // 6N (xx yy zz xy xz yz); empty when the file has none
};

// The images of frame after frame (docs/outputs.md): 0 at the first, then each frame's from the last
// frame's. The writer stores them so, and the reader recomputes them to check a file.
struct ImageTracker {
  std::vector<double> last_x, last_y, last_z;  // the last frame's wrapped positions
  double last_strain = 0, last_offset = 0;
  std::vector<std::int64_t> image;  // 3N: every particle's image now
  bool has_last = false;

  explicit ImageTracker(std::size_t n = 0) : image(3 * n, 0) {}
  // Moves on to frame s: a jump of about a box edge in y or z is a crossing; in x the image keeps
  // the unwrapped position closest to where the affine flow at its unwrapped height takes it.
  void advance(const analysis::Snapshot& s);
};

class TrajectoryWriter {
 public:
  // Opens the trajectory of a resumed run where it stands (its images continue from the last frame).
  TrajectoryWriter(h5::File& file, std::size_t n, const std::string& creator_version);
  // velocity: 3N; virial: 6N or nullptr (then the frame's virials are NaN, and says so).
  void append(const analysis::Snapshot& s, std::int64_t step, const std::vector<double>& velocity,
              const std::vector<double>* virial);

 private:
  struct Element {
    h5::Dataset value, step, time;
  };
  Element element(h5::Group& g, const std::string& name, h5::Type type, const std::vector<std::size_t>& shape);
  void append_time(Element& e, std::int64_t step, double time);

  std::size_t n_;
  Element position_, velocity_, image_, virial_, edges_, strain_, offset_;
  std::vector<double> row_;
  ImageTracker images_;  // what the next frame's images follow from
};

// All frames of a thicken output file's trajectory, as snapshots (positions and box). InputError
// naming the file and dataset if it has none or it is malformed.
std::vector<analysis::Snapshot> read_trajectory(const std::string& path);
std::size_t trajectory_frames(const std::string& path);
// One frame with everything stored for it (frame < 0 counts from the end). Its images are checked
// against those the frames up to it give (ImageTracker), its velocities against the flow.
TrajectoryFrame read_trajectory_frame(const std::string& path, std::int64_t frame);

}  // namespace thicken::io
