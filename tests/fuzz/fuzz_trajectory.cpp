// libFuzzer target: the trajectory reader (io::read_trajectory) on edited copies of a real output
// file's trajectory, or on raw bytes (h5_edit.hpp).
// Frames it returns must have the same particle count and box edges that are positive and finite.
#include <cmath>

#include "h5_edit.hpp"
#include "io/trajectory.hpp"

using namespace thicken;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = fuzz::h5_input(THICKEN_FUZZ_SEEDS "/trajectory/tiny-trajectory.h5", "in.h5", data, size);
  fuzz::expect_input_error_or_success([&] {
    const auto frames = io::read_trajectory(path);
    for (const auto& s : frames) {
      if (s.x.size() != frames[0].x.size() || s.y.size() != s.x.size() || s.z.size() != s.x.size())
        fuzz::broken("frames of different particle counts");
      for (int a = 0; a < 3; ++a)
        if (!(s.L[a] > 0 && std::isfinite(s.L[a]))) fuzz::broken("a box edge that is not positive and finite");
    }
  });
  return 0;
}
