// Cell-list contact search in O(N), Lees-Edwards aware (model.md §4 "Cell lists").
//
// Cells are at least as wide as the largest contact distance 2 max(a), so every contact partner of
// a particle lies in the 3 x 3 x 3 block around its cell. Across the z boundary the block in the
// other layer is centred on the x position moved by the LE offset (LF-DEM's "moving neighbours"),
// so partners straddling the sheared boundary are found too. The separation itself always goes
// through min_image(), the same function the O(N^2) reference uses, so both agree exactly.
#include <algorithm>
#include <cmath>

#include "analysis/contact_graph_detail.hpp"

namespace thicken::analysis::detail {

namespace {

inline int cell_index(double p, double inv_width, int n) {
  const int c = static_cast<int>(p * inv_width);
  return c < n ? c : n - 1;  // p == L after rounding
}

}  // namespace

void search_cells(const Snapshot& s, ContactGraph& g, CellListWorkspace& w) {
  const std::size_t n = s.size();
  const bool has_r = !s.radius.empty();
  double amax = 0.5;
  if (has_r) amax = n ? *std::max_element(s.radius.begin(), s.radius.end()) : 0.5;
  const double reach = 2.0 * amax;
  int nc[3];
  double inv_w[3];
  for (int a = 0; a < 3; ++a) {
    const double m = reach > 0 ? std::floor(g.box.L[a] / reach) : 3.0;
    nc[a] = static_cast<int>(std::min(m, 1e6));
  }
  // A sparse box would have far more cells than particles: coarsen (cells may be wider than reach).
  const double cells = double(nc[0]) * nc[1] * nc[2], budget = 8.0 * double(n) + 27.0;
  if (cells > budget) {
    const double f = std::cbrt(cells / budget);
    for (int a = 0; a < 3; ++a) nc[a] = std::min(nc[a], std::max(3, static_cast<int>(nc[a] / f)));
  }
  for (int a = 0; a < 3; ++a) inv_w[a] = nc[a] / g.box.L[a];
  // Fewer than 3 cells along an edge would visit a cell twice; such boxes are tiny anyway.
  if (nc[0] < 3 || nc[1] < 3 || nc[2] < 3) {
    search_all_pairs(s, g);
    return;
  }
  const std::size_t ncell = static_cast<std::size_t>(nc[0]) * nc[1] * nc[2];

  // Counting sort of particles by cell; positions copied in cell order for locality.
  w.cell_of.resize(n);
  w.cell_start.assign(ncell + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const int cx = cell_index(g.x[i], inv_w[0], nc[0]);
    const int cy = cell_index(g.y[i], inv_w[1], nc[1]);
    const int cz = cell_index(g.z[i], inv_w[2], nc[2]);
    const std::int32_t c = (cz * nc[1] + cy) * nc[0] + cx;
    w.cell_of[i] = c;
    ++w.cell_start[c + 1];
  }
  for (std::size_t c = 0; c < ncell; ++c) w.cell_start[c + 1] += w.cell_start[c];
  w.order.resize(n);
  w.cx.resize(n);
  w.cy.resize(n);
  w.cz.resize(n);
  w.cr.resize(n);
  w.fill.assign(w.cell_start.begin(), w.cell_start.end() - 1);
  for (std::size_t i = 0; i < n; ++i) {
    const std::int32_t p = w.fill[w.cell_of[i]]++;
    w.order[p] = static_cast<std::int32_t>(i);
    w.cx[p] = g.x[i];
    w.cy[p] = g.y[i];
    w.cz[p] = g.z[i];
    w.cr[p] = has_r ? s.radius[i] : 0.5;
  }

  g.neighbour.reserve(8 * n);
  g.shift.reserve(8 * n);
  const double Lx = g.box.L[0];
  for (std::size_t i = 0; i < n; ++i) {
    const double xi = g.x[i], yi = g.y[i], zi = g.z[i];
    const double ai = has_r ? s.radius[i] : 0.5;
    const int cy = cell_index(yi, inv_w[1], nc[1]);
    const int cz = cell_index(zi, inv_w[2], nc[2]);
    for (int dz = -1; dz <= 1; ++dz) {
      int lz = cz + dz;
      double xs = xi;
      // Partners in the layer across the boundary touch through their image shifted by the
      // offset: below z = 0 the image sits at x_j - delta, above z = Lz at x_j + delta.
      if (lz < 0) {
        lz += nc[2];
        xs += g.box.le_offset;
      } else if (lz >= nc[2]) {
        lz -= nc[2];
        xs -= g.box.le_offset;
      }
      xs -= std::floor(xs / Lx) * Lx;
      const int cxs = cell_index(xs, inv_w[0], nc[0]);
      for (int dy = -1; dy <= 1; ++dy) {
        int ly = cy + dy;
        ly += ly < 0 ? nc[1] : (ly >= nc[1] ? -nc[1] : 0);
        const std::int32_t rowbase = (lz * nc[1] + ly) * nc[0];
        for (int dx = -1; dx <= 1; ++dx) {
          int lx = cxs + dx;
          lx += lx < 0 ? nc[0] : (lx >= nc[0] ? -nc[0] : 0);
          const std::int32_t c = rowbase + lx;
          for (std::int32_t p = w.cell_start[c], e = w.cell_start[c + 1]; p < e; ++p) {
            const std::int32_t j = w.order[p];
            if (static_cast<std::size_t>(j) == i) continue;
            double ddx = w.cx[p] - xi, ddy = w.cy[p] - yi, ddz = w.cz[p] - zi;
            Shift sh;
            min_image(ddx, ddy, ddz, g.box, sh);
            const double r = ai + w.cr[p];
            if (ddx * ddx + ddy * ddy + ddz * ddz < r * r) {
              g.neighbour.push_back(j);
              g.shift.push_back(sh);
            }
          }
        }
      }
    }
    g.offset[i + 1] = static_cast<std::int64_t>(g.neighbour.size());
  }
}

}  // namespace thicken::analysis::detail
