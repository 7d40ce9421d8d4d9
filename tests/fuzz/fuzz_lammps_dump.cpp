// libFuzzer target: the LAMMPS dump reader (io::read_dump), with and without a time step and rate.
// Every frame it returns is what the analyses take: a box of positive finite edges, positions
// wrapped into [0, L), an offset in [0, Lx), one id per particle.
#include <cmath>

#include "fuzz_input.hpp"
#include "io/lammps_dump.hpp"

using namespace thicken;

namespace {
void check(const io::DumpFrame& f) {
  const auto& s = f.snap;
  for (int a = 0; a < 3; ++a)
    if (!(s.L[a] > 0 && std::isfinite(s.L[a]))) fuzz::broken("a box edge that is not positive and finite");
  if (!(s.le_offset >= 0 && s.le_offset < s.L[0])) fuzz::broken("le_offset outside [0, Lx)");
  const std::size_t n = f.size();
  if (s.x.size() != n || s.y.size() != n || s.z.size() != n) fuzz::broken("arrays of different lengths");
  for (std::size_t i = 0; i < n; ++i)
    if (!(s.x[i] >= 0 && s.x[i] < s.L[0] && s.y[i] >= 0 && s.y[i] < s.L[1] && s.z[i] >= 0 && s.z[i] < s.L[2]))
      fuzz::broken("a position outside [0, L)");
  if (!std::isfinite(s.time) || !std::isfinite(s.strain)) fuzz::broken("a non-finite time or strain");
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = fuzz::write_input("in.dump", data, size);
  fuzz::expect_input_error_or_success([&] {
    for (const auto& f : io::read_dump(path)) check(f);
  });
  fuzz::expect_input_error_or_success([&] {
    for (const auto& f : io::read_dump(path, {.dt = 1e-3, .rate = 2.0})) check(f);
  });
  return 0;
}
