#pragma once
#include <cstdint>
#include <utility>
#include <vector>

namespace thicken {
// Below this many particles a step takes microseconds and OpenMP fork/join (and, on a busy
// machine, spinning barriers) costs more than it saves: loops run serially. Results are identical.
inline constexpr std::int64_t kParallelMinParticles = 512;

// Particles (rows of the pair list) go in fixed chunks of kChunkRows: partial sums are per chunk and
// added in chunk order, so results never depend on the thread count.
inline constexpr std::int64_t kChunkRows = 64;

// Which contiguous range of chunks each thread runs (set from measured thread speeds: work_split.hpp).
struct ThreadChunks {
  std::vector<std::int64_t> first;  // thread t runs chunks [first[t], first[t + 1])

  // Thread t's range; an even split when the stored ranges are for another thread or chunk count.
  std::pair<std::int64_t, std::int64_t> range(int t, int nthreads, std::int64_t nchunks) const {
    if (static_cast<int>(first.size()) == nthreads + 1 && first[nthreads] == nchunks) return {first[t], first[t + 1]};
    return {nchunks * t / nthreads, nchunks * (t + 1) / nthreads};
  }
};
}  // namespace thicken
