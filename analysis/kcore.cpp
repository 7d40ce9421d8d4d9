// Batagelj & Zaversnik, "An O(m) algorithm for cores decomposition of networks" (2003): vertices
// kept sorted by current degree in one array with bucket starts; removing the lowest-degree vertex
// decrements each remaining neighbour's degree by moving it one bucket down in O(1).
#include "analysis/kcore.hpp"

#include <algorithm>

namespace thicken::analysis {

void core_numbers(const ContactGraph& g, std::vector<std::int32_t>& deg, KCoreWorkspace& w) {
  const std::int32_t n = static_cast<std::int32_t>(g.size());
  deg.resize(n);
  std::int32_t maxd = 0;
  for (std::int32_t i = 0; i < n; ++i) {
    deg[i] = g.degree(i);
    maxd = std::max(maxd, deg[i]);
  }
  w.bin.assign(maxd + 2, 0);
  for (std::int32_t i = 0; i < n; ++i) ++w.bin[deg[i]];
  std::int32_t start = 0;
  for (std::int32_t d = 0; d <= maxd; ++d) {
    const std::int32_t c = w.bin[d];
    w.bin[d] = start;
    start += c;
  }
  w.pos.resize(n);
  w.vert.resize(n);
  for (std::int32_t i = 0; i < n; ++i) {
    w.pos[i] = w.bin[deg[i]]++;
    w.vert[w.pos[i]] = i;
  }
  for (std::int32_t d = maxd; d > 0; --d) w.bin[d] = w.bin[d - 1];
  w.bin[0] = 0;
  // deg[] becomes the core number as vertices are peeled in order of current degree
  for (std::int32_t p = 0; p < n; ++p) {
    const std::int32_t v = w.vert[p];
    for (const std::int32_t u : g.row(v)) {
      if (deg[u] > deg[v]) {
        const std::int32_t du = deg[u], pu = w.pos[u], pw = w.bin[du], wv = w.vert[pw];
        if (u != wv) {
          w.pos[u] = pw;
          w.vert[pu] = wv;
          w.pos[wv] = pu;
          w.vert[pw] = u;
        }
        ++w.bin[du];
        --deg[u];
      }
    }
  }
}

std::vector<std::int32_t> core_numbers(const ContactGraph& g) {
  std::vector<std::int32_t> core;
  KCoreWorkspace w;
  core_numbers(g, core, w);
  return core;
}

}  // namespace thicken::analysis
