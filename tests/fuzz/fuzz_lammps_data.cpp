// libFuzzer target: the LAMMPS data file reader (io::read_lammps_data and its header-only form).
// A file that reads must hold what the scene resolver and the packing rely on: a box of positive
// finite extent and the atom count of its header, every per-atom array of that length.
#include <cmath>

#include "fuzz_input.hpp"
#include "io/lammps_data.hpp"

using namespace thicken;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = fuzz::write_input("in.data", data, size);
  auto check_box = [](const io::LammpsData& d) {
    for (int a = 0; a < 3; ++a)
      if (!(d.length(a) > 0 && std::isfinite(d.length(a)))) fuzz::broken("box without a positive finite extent");
    if (d.natoms < 1) fuzz::broken("atom count < 1");
  };
  fuzz::expect_input_error_or_success([&] { check_box(io::read_lammps_data_header(path)); });
  fuzz::expect_input_error_or_success([&] {
    const io::LammpsData d = io::read_lammps_data(path);
    check_box(d);
    const std::size_t n = d.size();
    if (static_cast<std::int64_t>(n) != d.natoms) fuzz::broken("atom count differs from the header");
    for (const auto* v : {&d.diameter, &d.density, &d.x, &d.y, &d.z})
      if (v->size() != n) fuzz::broken("per-atom arrays of different lengths");
    for (std::size_t i = 0; i < n; ++i)
      if (!std::isfinite(d.x[i]) || !std::isfinite(d.y[i]) || !std::isfinite(d.z[i]) || !(d.diameter[i] > 0))
        fuzz::broken("an atom with a non-finite position or a diameter that is not positive");
  });
  return 0;
}
