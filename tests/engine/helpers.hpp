#pragma once
// Small builders shared by the engine tests: scenes with chosen terms, hand-placed particles.
#include <cstdint>
#include <random>
#include <vector>

#include "engine/packing.hpp"
#include "engine/params.hpp"
#include "engine/simulation.hpp"

namespace thicken::testing {

// A quiet scene: no shear, no noise, every interaction off; tests switch on what they check.
inline Scene bare_scene() {
  Scene s;
  s.flow.rate = 0.0;
  s.contact.enabled = false;
  s.lubrication.enabled = false;
  s.thermal.kT = 0.0;
  s.drag.eta0 = 0.0;
  s.integrator.dt = 1e-5;
  return s;
}

inline InitialState two_particles(double L, const double xi[3], const double xj[3]) {
  InitialState st;
  st.L[0] = st.L[1] = st.L[2] = L;
  st.x = {xi[0], xj[0]};
  st.y = {xi[1], xj[1]};
  st.z = {xi[2], xj[2]};
  return st;
}

// Index of the particle with this tag in the engine's (sorted) arrays.
inline std::size_t index_of(const Particles& p, std::int32_t tag) {
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.tag[i] == tag) return i;
  return p.size();
}

// A simple cubic lattice of n_side^3 sites with this spacing, sites at (k + 1/2) spacing.
inline InitialState cubic_lattice(int n_side, double spacing) {
  InitialState st;
  st.L[0] = st.L[1] = st.L[2] = n_side * spacing;
  for (int a = 0; a < n_side; ++a)
    for (int b = 0; b < n_side; ++b)
      for (int c = 0; c < n_side; ++c) {
        st.x.push_back((a + 0.5) * spacing);
        st.y.push_back((b + 0.5) * spacing);
        st.z.push_back((c + 0.5) * spacing);
      }
  return st;
}

// A dense random state: a jittered simple cubic lattice of spacing ~ (pi/6/phi)^(1/3), so that many
// pairs are in contact or lubrication range; positions in [0, L).
inline InitialState jittered_lattice(int n_side, double phi, double jitter, std::uint64_t seed) {
  InitialState st = cubic_lattice(n_side, std::cbrt(M_PI / 6 / phi));
  const double L = st.L[0];
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-jitter, jitter);
  auto wrap = [L](double v) { return v - L * std::floor(v / L); };
  for (std::size_t i = 0; i < st.x.size(); ++i) {
    st.x[i] = wrap(st.x[i] + u(rng));
    st.y[i] = wrap(st.y[i] + u(rng));
    st.z[i] = wrap(st.z[i] + u(rng));
  }
  return st;
}

// N spheres of the built-in overlap-free packing at volume fraction phi, at rest.
inline InitialState packed(std::int64_t N, double phi, std::uint64_t seed) {
  const Packing pk = make_packing(N, packing_box_length(N, phi), seed);
  InitialState st;
  st.L[0] = st.L[1] = st.L[2] = pk.L;
  st.x = pk.x, st.y = pk.y, st.z = pk.z;
  return st;
}

}  // namespace thicken::testing
