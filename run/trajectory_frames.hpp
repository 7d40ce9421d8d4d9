#pragma once
// The trajectory of a run: every cadence.trajectory steps a frame of positions, velocities and
// per-particle virials (the step makes a stress pass for them) into the output's H5MD group.
#include <cstdint>
#include <vector>

#include "io/h5.hpp"
#include "io/trajectory.hpp"
#include "run/observer.hpp"
#include "run/snapshot_fill.hpp"

namespace thicken::run {

class TrajectoryFrames : public Observer {
 public:
  // rows: the frames the output already holds (a resumed run's).
  TrajectoryFrames(io::h5::File& file, std::size_t n, std::uint64_t every, SnapshotFill fill, std::int64_t rows);

  bool needs_virials(std::uint64_t k) const override { return k % every_ == 0; }
  void stepped(const Run& run, std::uint64_t k) override;
  void sync(io::RunProgress& p) override { p.trajectory_rows = rows_; }

 private:
  io::TrajectoryWriter writer_;
  std::uint64_t every_;
  SnapshotFill fill_;
  std::int64_t rows_;
  analysis::Snapshot snap_;
  std::vector<double> velocity_, virial_;
};

}  // namespace thicken::run
