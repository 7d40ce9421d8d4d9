#pragma once
#include <cstdint>

namespace thicken {
// Below this many particles a step takes microseconds and OpenMP fork/join (and, on a busy
// machine, spinning barriers) costs more than it saves: loops run serially. Results are identical.
inline constexpr std::int64_t kParallelMinParticles = 512;
}  // namespace thicken
