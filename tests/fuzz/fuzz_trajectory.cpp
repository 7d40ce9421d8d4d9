// libFuzzer target: the trajectory reader (io::read_trajectory) on the bytes of an HDF5 file.
// Frames it returns must have the same particle count and box edges that are positive and finite.
#include <cmath>

#include "fuzz_input.hpp"
#include "io/trajectory.hpp"

using namespace thicken;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = fuzz::write_input("in.h5", data, size);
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
