#pragma once
// Lees-Edwards geometry for the analyses (model.md §4): the minimum image of a separation and the
// integer image shift it used, and the wrapping of a position into the primary box.
//
// Image lattice. With the LE offset delta the periodic images of a point r are r + T(a, b, c) with
//   T(a, b, c) = (a Lx + c delta, b Ly, c Lz),   a, b, c integers,
// i.e. the lattice spanned by e1 = (Lx,0,0), e2 = (0,Ly,0), e3 = (delta,0,Lz). Translations add, so the
// integer triples (a, b, c) add too: this is what lets union-find carry image offsets (winding.hpp).
#include <cmath>
#include <cstdint>

#include "analysis/snapshot.hpp"

namespace thicken::analysis {

struct Box {
  double L[3] = {0, 0, 0};
  double le_offset = 0.0;  // delta: x shift of the image above z + Lz
  static Box of(const Snapshot& s) { return Box{{s.L[0], s.L[1], s.L[2]}, s.le_offset}; }
};

// Image shift (a, b, c) of one contact: coordinates in the lattice T above. Contacts never span more
// than one box crossing per axis, so 8 bits are plenty.
struct Shift {
  std::int8_t a = 0, b = 0, c = 0;
  friend bool operator==(const Shift&, const Shift&) = default;
  Shift operator-() const { return {std::int8_t(-a), std::int8_t(-b), std::int8_t(-c)}; }
};

// Minimum image of dr = r_j - r_i (model.md §4, LF-DEM periodizeDiff): first the z crossing, which
// moves x by the offset, then x and y wrapped into [-L/2, L/2). On return (dx, dy, dz) is the
// separation to the image r_j + T(s). Requires |dr_alpha| < L_alpha on entry (wrapped positions).
inline void min_image(double& dx, double& dy, double& dz, const Box& box, Shift& s) {
  s.c = 0;
  if (dz > 0.5 * box.L[2]) {
    dz -= box.L[2];
    dx -= box.le_offset;
    s.c = -1;
  } else if (dz < -0.5 * box.L[2]) {
    dz += box.L[2];
    dx += box.le_offset;
    s.c = 1;
  }
  const double fa = std::floor(dx / box.L[0] + 0.5);
  dx -= fa * box.L[0];
  s.a = static_cast<std::int8_t>(-fa);
  const double fb = std::floor(dy / box.L[1] + 0.5);
  dy -= fb * box.L[1];
  s.b = static_cast<std::int8_t>(-fb);
}

// Wrap a position into [0, L) with the LE rule of model.md §4 (z first, moving x by the offset).
// Snapshots should already be wrapped; this makes the analyses robust to dumps that are not.
inline void wrap_position(double& x, double& y, double& z, const Box& box) {
  const double fc = std::floor(z / box.L[2]);
  z -= fc * box.L[2];
  x -= fc * box.le_offset;
  x -= std::floor(x / box.L[0]) * box.L[0];
  y -= std::floor(y / box.L[1]) * box.L[1];
  // floor() can leave exactly L after rounding of a tiny negative value
  if (x >= box.L[0]) x = 0.0;
  if (y >= box.L[1]) y = 0.0;
  if (z >= box.L[2]) z = 0.0;
}

}  // namespace thicken::analysis
