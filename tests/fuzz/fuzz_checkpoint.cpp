// libFuzzer target: the checkpoint reader (io::read_checkpoint) on edited copies of a real
// checkpoint, or on raw bytes (h5_edit.hpp). A
// checkpoint that reads must be one the engine can restore without reading out of bounds: the
// pair list's rows and transposed rows are offsets into their arrays, every column and pair index
// within range, the tags a permutation.
#include <algorithm>
#include <vector>

#include "h5_edit.hpp"
#include "io/checkpoint.hpp"

using namespace thicken;

namespace {
template <class V>
void check_offsets(const V& row, std::size_t n, std::size_t total, const char* name) {
  if (row.size() != n + 1 || row[0] != 0 || static_cast<std::size_t>(row[n]) != total)
    fuzz::broken(std::string(name) + ": not n + 1 offsets from 0 to the number of pairs");
  for (std::size_t i = 0; i < n; ++i)
    if (row[i + 1] < row[i]) fuzz::broken(std::string(name) + ": offsets decrease");
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = fuzz::h5_input(THICKEN_FUZZ_SEEDS "/checkpoint/tiny.ckpt", "in.ckpt", data, size);
  fuzz::expect_input_error_or_success([&] {
    std::string toml;
    io::RunProgress progress;
    const SimulationState st = io::read_checkpoint(path, &toml, &progress);
    const std::size_t n = st.particles.tag.size();
    const auto& l = st.pairs;
    const std::size_t pairs = l.col.size();
    for (const auto* v : {&st.particles.y, &st.particles.z, &st.particles.vx, &st.particles.wz, &st.particles.dz})
      if (v->size() != n) fuzz::broken("particle arrays of different lengths");
    check_offsets(l.row, n, pairs, "pairs/row");
    check_offsets(l.trow, n, pairs, "pairs/trow");
    if (l.tpair.size() != pairs || l.hy.size() != pairs || l.hz.size() != pairs)
      fuzz::broken("pair arrays of different lengths");
    for (std::size_t k = 0; k < pairs; ++k)
      if (l.col[k] < 0 || static_cast<std::size_t>(l.col[k]) >= n || l.tpair[k] < 0 ||
          static_cast<std::size_t>(l.tpair[k]) >= pairs)
        fuzz::broken("a pair index out of range");
    std::vector<bool> seen(n, false);
    for (const auto t : st.particles.tag) {
      if (t < 0 || static_cast<std::size_t>(t) >= n || seen[t]) fuzz::broken("tags are not a permutation");
      seen[t] = true;
    }
  });
  return 0;
}
