#pragma once
// Which directions a cluster wraps in, from the image offsets of the loops it closes.
//
// Union-find (image_union_find.hpp) gives every closed loop a net image count w = (a, b, c) in the
// lattice T(a, b, c) = (a Lx + c delta, b Ly, c Lz) of lees_edwards.hpp. The loops of a cluster span
// a sublattice W; we keep a basis of it (at most 3 vectors) and read off:
//   wraps along z  <=> some w in W has c != 0,
//   wraps along y  <=> some w in W has b != 0,
//   wraps along x  <=> some w in W has c == 0 and a != 0.
// The x rule is stricter than "a != 0" on purpose. The LE offset is only defined modulo Lx, and
// relabelling delta -> delta + Lx maps (a, b, c) -> (a - c, b, c): a loop that crosses z has no
// well-defined x winding (a chain tilted by delta per Lz would start or stop "wrapping x" each time
// the offset wraps, with nothing changing physically). Loops with c == 0 keep their a under the
// relabelling, so the flags below are invariant. A cluster that percolates in 3D (rank 3) has all
// three flags. rank() is the dimension of W: 1 a wrapping chain, 2 a sheet, 3 a 3D network.
#include <array>
#include <cstdint>

namespace thicken::analysis {

using Image = std::array<std::int64_t, 3>;

class Winding {
 public:
  // Adds a loop vector; keeps it only if it raises the rank.
  void add(const Image& w) {
    if (rank_ == 3 || (w[0] == 0 && w[1] == 0 && w[2] == 0)) return;
    if (rank_ == 1 && cross_is_zero(v_[0], w)) return;
    if (rank_ == 2 && det(v_[0], v_[1], w) == 0) return;
    v_[rank_++] = w;
  }
  void merge(const Winding& o) {
    for (int i = 0; i < o.rank_; ++i) add(o.v_[i]);
  }
  int rank() const { return rank_; }
  // Bit alpha set when the cluster wraps along axis alpha (x = 0, y = 1, z = 2).
  std::uint8_t axes() const {
    std::uint8_t m = 0;
    int kz = -1;
    for (int i = 0; i < rank_; ++i) {
      if (v_[i][1] != 0) m |= 2;
      if (v_[i][2] != 0) {
        m |= 4;
        if (kz < 0) kz = i;
      }
    }
    // x: a vector of span(W) with c = 0 and a != 0; eliminate c against one vector that has it.
    for (int i = 0; i < rank_; ++i) {
      const std::int64_t a = kz < 0 ? v_[i][0] : v_[kz][2] * v_[i][0] - v_[i][2] * v_[kz][0];
      if (i != kz && a != 0) m |= 1;
    }
    return m;
  }

 private:
  static bool cross_is_zero(const Image& p, const Image& q) {
    return p[1] * q[2] - p[2] * q[1] == 0 && p[2] * q[0] - p[0] * q[2] == 0 && p[0] * q[1] - p[1] * q[0] == 0;
  }
  static std::int64_t det(const Image& p, const Image& q, const Image& r) {
    return p[0] * (q[1] * r[2] - q[2] * r[1]) - p[1] * (q[0] * r[2] - q[2] * r[0]) + p[2] * (q[0] * r[1] - q[1] * r[0]);
  }
  std::array<Image, 3> v_{};
  int rank_ = 0;
};

}  // namespace thicken::analysis
