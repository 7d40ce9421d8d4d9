#include "analysis/slab_percolation.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <stdexcept>

namespace thicken::analysis {

int slab_count(double L, double w) {
  if (!(w > 0.0)) throw std::invalid_argument("slab_width must be > 0");
  const double q = L / w;
  const double n = std::ceil(q * (1.0 - 1e-9));
  if (n > 1e7) throw std::invalid_argument("slab_width gives more than 1e7 slabs");
  return std::max(1, static_cast<int>(n));
}

void build_slab_index(const ContactGraph& g, double w, SlabIndex& out) {
  const std::size_t np = g.size();
  const std::vector<double>* pos[3] = {&g.x, &g.y, &g.z};
  for (int a = 0; a < 3; ++a) {
    const int n = slab_count(g.box.L[a], w);
    out.n[a] = n;
    out.width[a] = g.box.L[a] / n;
    const double inv = n / g.box.L[a];
    out.slab[a].resize(np);
    for (std::size_t i = 0; i < np; ++i) {
      const int s = static_cast<int>((*pos[a])[i] * inv);
      out.slab[a][i] = s < n ? s : n - 1;
    }
  }
}

void slab_percolation(const ClusterSet& cs, const SlabIndex& sl, std::vector<std::uint8_t>& axes, SlabWorkspace& w) {
  const std::size_t nc = cs.n_clusters();
  axes.assign(nc, 0);
  const std::int64_t need = std::min({sl.n[0], sl.n[1], sl.n[2]});
  int words[3], base[3];
  int row = 0;
  for (int a = 0; a < 3; ++a) {
    words[a] = (sl.n[a] + 63) / 64;
    base[a] = row;
    row += words[a];
  }
  w.candidate.assign(nc, -1);
  std::int32_t ncand = 0;
  for (std::size_t c = 0; c < nc; ++c)
    if (cs.size[c] >= need) w.candidate[c] = ncand++;
  if (ncand == 0) return;
  w.bits.assign(static_cast<std::size_t>(ncand) * row, 0);
  const std::size_t np = cs.label.size();
  for (std::size_t i = 0; i < np; ++i) {
    const std::int32_t c = cs.label[i];
    if (c < 0 || w.candidate[c] < 0) continue;
    std::uint64_t* b = w.bits.data() + static_cast<std::size_t>(w.candidate[c]) * row;
    for (int a = 0; a < 3; ++a) {
      const std::int32_t s = sl.slab[a][i];
      b[base[a] + (s >> 6)] |= std::uint64_t{1} << (s & 63);
    }
  }
  for (std::size_t c = 0; c < nc; ++c) {
    if (w.candidate[c] < 0) continue;
    const std::uint64_t* b = w.bits.data() + static_cast<std::size_t>(w.candidate[c]) * row;
    for (int a = 0; a < 3; ++a) {
      int filled = 0;
      for (int k = 0; k < words[a]; ++k) filled += std::popcount(b[base[a] + k]);
      if (filled == sl.n[a]) axes[c] |= std::uint8_t(1u << a);
    }
  }
}

}  // namespace thicken::analysis
