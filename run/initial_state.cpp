#include "run/initial_state.hpp"

#include <fmt/format.h>

#include <cmath>

#include "engine/errors.hpp"
#include "engine/packing.hpp"
#include "io/lammps_data.hpp"

namespace thicken::run {

InitialState make_initial_state(const Scene& scene) {
  InitialState st;
  if (scene.system.init == "pack") {
    const Packing pk = make_packing(scene.system.N, scene.system.L, scene.system.seed);
    st.L[0] = st.L[1] = st.L[2] = pk.L;
    st.x = pk.x, st.y = pk.y, st.z = pk.z;
    return st;
  }
  const io::LammpsData d = io::read_lammps_data(scene.system.init);
  // Box shape and atom count were checked against the scene by io::load_scene (header only);
  // the diameters need the whole file.
  for (std::size_t i = 0; i < d.size(); ++i)
    if (std::abs(d.diameter[i] - 1.0) > 1e-9)
      throw InputError(
          fmt::format("{}: system.init: atom {} has diameter {}; thicken's spheres are "
                      "monodisperse with d = 1",
                      scene.system.init, d.id[i], d.diameter[i]));
  for (int a = 0; a < 3; ++a) st.L[a] = d.length(a);
  st.x.resize(d.size()), st.y.resize(d.size()), st.z.resize(d.size());
  for (std::size_t i = 0; i < d.size(); ++i) {
    st.x[i] = d.x[i] - d.lo[0];
    st.y[i] = d.y[i] - d.lo[1];
    st.z[i] = d.z[i] - d.lo[2];
  }
  return st;  // velocities start on the imposed flow, as for a packing
}

}  // namespace thicken::run
