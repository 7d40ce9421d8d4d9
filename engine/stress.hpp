#pragma once
// Virial stress (model.md §3): sigma = (1/V) [ sum_pairs sym(dr (x) F_i) - sum_i m v' (x) v' ], with
// dr = x_j - x_i, F_i the force on i, v' the peculiar velocity. Components in LAMMPS order.
#include <array>

namespace thicken {

enum Component { XX = 0, YY, ZZ, XY, XZ, YZ };
inline constexpr const char* kComponentNames = "xx yy zz xy xz yz";

using Stress = std::array<double, 6>;

// Terms reported separately, all the way to the output (conventions.md /timeseries/stress_<term>).
// REPULSION (a pair term) comes after KINETIC so that the first five keep their places in the
// checkpoints written before it (io/checkpoint.cpp).
enum Term { CONTACT = 0, FRICTION, LUBRICATION, BROWNIAN, KINETIC, REPULSION, NTERMS };
inline constexpr const char* kTermNames[NTERMS] = {"contact",  "friction", "lubrication",
                                                   "brownian", "kinetic",  "repulsion"};
// Whether a term is a pair virial (every term but the kinetic one).
inline constexpr bool is_pair_term(int t) { return t != KINETIC; }

struct StressByTerm {
  std::array<Stress, NTERMS> term{};

  Stress total() const {
    Stress s{};
    for (const auto& t : term)
      for (int c = 0; c < 6; ++c) s[c] += t[c];
    return s;
  }
  void add(const StressByTerm& o, double w = 1.0) {
    for (int t = 0; t < NTERMS; ++t)
      for (int c = 0; c < 6; ++c) term[t][c] += w * o.term[t][c];
  }
  void scale(double w) {
    for (auto& t : term)
      for (double& c : t) c *= w;
  }
};

// Symmetrised dr (x) F, accumulated in place (LF-DEM's outer_sym).
inline void add_virial(Stress& s, double dx, double dy, double dz, double fx, double fy, double fz) {
  s[XX] += dx * fx;
  s[YY] += dy * fy;
  s[ZZ] += dz * fz;
  s[XY] += 0.5 * (dx * fy + dy * fx);
  s[XZ] += 0.5 * (dx * fz + dz * fx);
  s[YZ] += 0.5 * (dy * fz + dz * fy);
}

}  // namespace thicken
