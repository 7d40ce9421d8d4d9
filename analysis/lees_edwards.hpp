#pragma once
// Lees-Edwards geometry for the analyses (model.md §4): the engine's box (engine/lees_edwards.hpp,
// one minimum image and one wrap for both), built from a snapshot, and the integer image shift of a
// contact.
//
// Image lattice. With the LE offset delta the periodic images of a point r are r + T(a, b, c) with
//   T(a, b, c) = (a Lx + c delta, b Ly, c Lz),   a, b, c integers,
// i.e. the lattice spanned by e1 = (Lx,0,0), e2 = (0,Ly,0), e3 = (delta,0,Lz). Translations add, so the
// integer triples (a, b, c) add too: this is what lets union-find carry image offsets (winding.hpp).
#include <cmath>
#include <cstdint>

#include "analysis/snapshot.hpp"
#include "engine/lees_edwards.hpp"

namespace thicken::analysis {

using Box = thicken::Box;

// The snapshot's box, its offset brought into [0, Lx) (the minimum image assumes |dr_x| < 2 Lx after
// the shift; the winding bookkeeping does not depend on it, winding.hpp).
inline Box box_of(const Snapshot& s) {
  Box b;
  b.set_lengths(s.L[0], s.L[1], s.L[2]);
  b.offset = s.le_offset - std::floor(s.le_offset / s.L[0]) * s.L[0];
  if (b.offset >= s.L[0]) b.offset = 0.0;
  return b;
}

// Image shift (a, b, c) of one contact: coordinates in the lattice T above. Contacts never span more
// than one box crossing per axis, so 8 bits are plenty.
struct Shift {
  std::int8_t a = 0, b = 0, c = 0;
  friend bool operator==(const Shift&, const Shift&) = default;
  Shift operator-() const { return {std::int8_t(-a), std::int8_t(-b), std::int8_t(-c)}; }
};

// Minimum image of dr = r_j - r_i: on return (dx, dy, dz) is the separation to the image r_j + T(s).
// Requires |dr_alpha| < L_alpha on entry (wrapped positions).
inline void min_image(double& dx, double& dy, double& dz, const Box& box, Shift& s) {
  int a, b;
  s.c = static_cast<std::int8_t>(box.minimum_image(dx, dy, dz, a, b));
  s.a = static_cast<std::int8_t>(a);
  s.b = static_cast<std::int8_t>(b);
}

}  // namespace thicken::analysis
