#pragma once
// Two particles at exactly the same position: no run puts two spheres' centres together (their
// contact force would be NaN), but data a disk lost and zeroed puts many of them at the origin. The
// checkpoint and trajectory readers refuse such states before the engine or an analysis uses them.
#include <cstddef>
#include <optional>
#include <span>
#include <utility>

namespace thicken::io {

// A pair (i < j) of particles with equal x, y and z, if any: O(N log N).
std::optional<std::pair<std::size_t, std::size_t>> coincident_particles(std::span<const double> x,
                                                                        std::span<const double> y,
                                                                        std::span<const double> z);

}  // namespace thicken::io
