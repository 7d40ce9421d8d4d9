#pragma once
// Union-find that carries each particle's image offset relative to its root (model.md §8, the
// wrapping criterion): o(i) is the lattice translation T(o(i)) (lees_edwards.hpp) that places the
// copy of i belonging to the root's copy of the cluster. A contact i -> j with shift s says that
// the copy of j next to i's copy is at T(o(i) + s). If j is already in the cluster, the bond closes
// a loop with net image count w = o(i) + s - o(j); w != 0 means the cluster wraps (winding.hpp).
// Union by size and path halving keep every operation near O(1).
#include <cstdint>
#include <utility>
#include <vector>

#include "analysis/lees_edwards.hpp"
#include "analysis/winding.hpp"

namespace thicken::analysis {

class ImageUnionFind {
 public:
  struct Off {
    std::int32_t a = 0, b = 0, c = 0;
  };

  void reset(std::size_t n) {
    parent_.resize(n);
    for (std::size_t i = 0; i < n; ++i) parent_[i] = static_cast<std::int32_t>(i);
    size_.assign(n, 1);
    off_.assign(n, Off{});
    wid_.assign(n, -1);
    windings_.clear();
  }

  // Root of i; o receives the offset of i relative to the root. Path halving: each visited node is
  // re-hung on its grandparent, its offset composed with its old parent's.
  std::int32_t find(std::int32_t i, Off& o) {
    o = Off{};
    std::int32_t x = i;
    while (parent_[x] != x) {
      const std::int32_t p = parent_[x];
      const std::int32_t gp = parent_[p];
      if (gp != p) {
        off_[x].a += off_[p].a;
        off_[x].b += off_[p].b;
        off_[x].c += off_[p].c;
        parent_[x] = gp;
      }
      o.a += off_[x].a;
      o.b += off_[x].b;
      o.c += off_[x].c;
      x = parent_[x];
    }
    return x;
  }
  std::int32_t find(std::int32_t i) {
    Off o;
    return find(i, o);
  }

  // The contact i -> j whose partner image is r_j + T(s).
  void link(std::int32_t i, std::int32_t j, Shift s) {
    Off oi, oj;
    std::int32_t ri = find(i, oi), rj = find(j, oj);
    // w = o(i) + s - o(j): the loop's net image count if i and j already share a root, otherwise
    // the offset that re-hangs j's root so that o(j) becomes o(i) + s.
    const Off w{oi.a + s.a - oj.a, oi.b + s.b - oj.b, oi.c + s.c - oj.c};
    if (ri == rj) {
      if (w.a | w.b | w.c) winding_of(ri).add(Image{w.a, w.b, w.c});
      return;
    }
    Off hang = w;  // offset of rj relative to ri
    if (size_[ri] < size_[rj]) {
      std::swap(ri, rj);
      hang = Off{-w.a, -w.b, -w.c};
    }
    parent_[rj] = ri;
    off_[rj] = hang;
    size_[ri] += size_[rj];
    if (wid_[rj] >= 0) {
      winding_of(ri).merge(windings_[wid_[rj]]);
      wid_[rj] = -1;
    }
  }

  std::int64_t size_of_root(std::int32_t r) const { return size_[r]; }
  // Wrap flags (bit per axis) and rank of the loops of the cluster rooted at r.
  std::uint8_t axes_of_root(std::int32_t r) const { return wid_[r] < 0 ? 0 : windings_[wid_[r]].axes(); }
  int rank_of_root(std::int32_t r) const { return wid_[r] < 0 ? 0 : windings_[wid_[r]].rank(); }

 private:
  Winding& winding_of(std::int32_t r) {
    if (wid_[r] < 0) {
      wid_[r] = static_cast<std::int32_t>(windings_.size());
      windings_.emplace_back();
    }
    return windings_[wid_[r]];
  }
  std::vector<std::int32_t> parent_;
  std::vector<std::int64_t> size_;
  std::vector<Off> off_;
  std::vector<std::int32_t> wid_;  // index into windings_ for roots that closed a loop, else -1
  std::vector<Winding> windings_;
};

}  // namespace thicken::analysis
