#include "run/trajectory_frames.hpp"

#include "io/version.hpp"
#include "run/run.hpp"

namespace thicken::run {

TrajectoryFrames::TrajectoryFrames(io::h5::File& file, std::size_t n, std::uint64_t every, SnapshotFill fill,
                                   std::int64_t rows)
    : writer_(file, n, io::thicken_version()), every_(every), fill_(fill), rows_(rows) {}

void TrajectoryFrames::stepped(const Run& run, std::uint64_t k) {
  if (k % every_ != 0) return;
  const Simulation& sim = run.sim();
  fill_(sim, snap_, false);
  sim.state_in_tag_order(velocity_, 1);
  const bool virials = sim.particle_virials(virial_);
  writer_.append(snap_, static_cast<std::int64_t>(sim.steps()), velocity_, virials ? &virial_ : nullptr);
  ++rows_;
}

}  // namespace thicken::run
