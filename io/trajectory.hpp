#pragma once
// The optional trajectory of a run in its HDF5 file, H5MD-like under /particles/all (conventions.md):
// position (frames x 3N, row = x0 y0 z0 x1 ...; wrapped, tag order), and per frame step, time,
// strain, le_offset and box edges. `thicken analyze` reads it back as snapshots.
#include <cstdint>
#include <string>
#include <vector>

#include "analysis/snapshot.hpp"
#include "io/h5.hpp"

namespace thicken::io {

class TrajectoryWriter {
 public:
  TrajectoryWriter(h5::File& file, std::size_t n);
  void append(const analysis::Snapshot& s, std::int64_t step);

 private:
  std::size_t n_;
  h5::Dataset position_, step_, time_, strain_, offset_, edges_;
  std::vector<double> row_;
};

// All frames of a thicken output file's trajectory. InputError naming the file and dataset if it
// has none or it is malformed.
std::vector<analysis::Snapshot> read_trajectory(const std::string& path);

}  // namespace thicken::io
