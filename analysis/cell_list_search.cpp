// Cell-list contact search in O(N), Lees-Edwards aware (model.md §4 "Cell lists").
//
// Cells are at least as wide as the largest contact distance 2 max(a), so every contact partner of
// a particle lies in the 3 x 3 x 3 block around its cell. Across the z boundary the block in the
// other layer is centred on the x position moved by the LE offset (LF-DEM's "moving neighbours"),
// so partners straddling the sheared boundary are found too. Each block row is scanned as runs of
// consecutive cells with one known image shift, so the inner loop is a plain distance test with no
// minimum-image arithmetic; each pair is tested once, from the particle earlier in cell order.
// With at least 3 cells per edge the image found is the unique one within L/3, i.e. the minimum
// image of model.md §4; tests compare with the O(N^2) reference that uses min_image().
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

  // Pairs (p < q in cell order) found from the lower one, then scattered into CSR rows. The inner
  // loop writes every candidate and advances only on a contact (branch free); capacity is ensured
  // per run of cells, so it needs no checks either.
  const double Lx = g.box.L[0], Ly = g.box.L[1], Lz = g.box.L[2], delta = g.box.offset;
  const double *X = w.cx.data(), *Y = w.cy.data(), *Z = w.cz.data(), *R = w.cr.data();
  const std::int32_t* order = w.order.data();
  const std::int32_t* start = w.cell_start.data();
  if (w.pairs.size() < 8 * n + 64) w.pairs.resize(8 * n + 64);
  std::size_t np = 0;
  for (int cz = 0; cz < nc[2]; ++cz)
    for (int cy = 0; cy < nc[1]; ++cy)
      for (int cx = 0; cx < nc[0]; ++cx) {
        const std::int32_t cell = (cz * nc[1] + cy) * nc[0] + cx;
        for (std::int32_t p = start[cell]; p < start[cell + 1]; ++p) {
          const double xi = X[p], yi = Y[p], zi = Z[p], ai = R[p];
          const std::int32_t i = order[p];
          for (int dz = -1; dz <= 1; ++dz) {
            int lz = cz + dz;
            // c: the partner touches through its image at z_j + c Lz, whose x is x_j + c delta, so
            // its x cells are the ones around x_i - c delta (LF-DEM's moving neighbours across z).
            const int c = lz < 0 ? -1 : (lz >= nc[2] ? 1 : 0);
            lz -= c * nc[2];
            int m = 0, cxs = cx;
            if (c != 0) {
              const double xraw = xi - c * delta;
              const double fm = std::floor(xraw / Lx);
              m = static_cast<int>(fm);
              cxs = cell_index(xraw - fm * Lx, inv_w[0], nc[0]);
            }
            // the three x cells as at most two runs of consecutive cells, each with one x wrap
            int run_lo[2], run_hi[2], run_wx[2], nrun = 0;
            if (cxs == 0) {
              run_lo[0] = nc[0] - 1, run_hi[0] = nc[0] - 1, run_wx[0] = -1;
              run_lo[1] = 0, run_hi[1] = 1, run_wx[1] = 0;
              nrun = 2;
            } else if (cxs == nc[0] - 1) {
              run_lo[0] = cxs - 1, run_hi[0] = cxs, run_wx[0] = 0;
              run_lo[1] = 0, run_hi[1] = 0, run_wx[1] = 1;
              nrun = 2;
            } else {
              run_lo[0] = cxs - 1, run_hi[0] = cxs + 1, run_wx[0] = 0;
              nrun = 1;
            }
            for (int dy = -1; dy <= 1; ++dy) {
              int ly = cy + dy;
              const int b = ly < 0 ? -1 : (ly >= nc[1] ? 1 : 0);
              ly -= b * nc[1];
              const std::int32_t rowbase = (lz * nc[1] + ly) * nc[0];
              for (int r = 0; r < nrun; ++r) {
                const std::int32_t q0 = std::max(start[rowbase + run_lo[r]], p + 1);
                const std::int32_t q1 = start[rowbase + run_hi[r] + 1];
                if (q0 >= q1) continue;
                if (np + static_cast<std::size_t>(q1 - q0) > w.pairs.size())
                  w.pairs.resize(2 * w.pairs.size() + (q1 - q0));
                PairEntry* out = w.pairs.data();
                const int a = run_wx[r] + m;
                const Shift sh{std::int8_t(a), std::int8_t(b), std::int8_t(c)};
                // partner image r_j + T(a, b, c) of lees_edwards.hpp, relative to r_i
                const double tx = a * Lx + c * delta - xi, ty = b * Ly - yi, tz = c * Lz - zi;
                for (std::int32_t q = q0; q < q1; ++q) {
                  const double dx = X[q] + tx, dy2 = Y[q] + ty, dz2 = Z[q] + tz;
                  const double reach_ij = ai + R[q];
                  out[np] = PairEntry{i, order[q], sh};
                  np += dx * dx + dy2 * dy2 + dz2 * dz2 < reach_ij * reach_ij;
                }
              }
            }
          }
        }
      }
  // CSR by counting sort on the first index, both orientations
  const PairEntry* pairs = w.pairs.data();
  for (std::size_t e = 0; e < np; ++e) {
    ++g.offset[pairs[e].i + 1];
    ++g.offset[pairs[e].j + 1];
  }
  for (std::size_t i = 0; i < n; ++i) g.offset[i + 1] += g.offset[i];
  g.neighbour.resize(g.offset[n]);
  g.shift.resize(g.offset[n]);
  w.next.assign(g.offset.begin(), g.offset.end() - 1);
  for (std::size_t e = 0; e < np; ++e) {
    const PairEntry& pe = pairs[e];
    const std::int64_t fi = w.next[pe.i]++, fj = w.next[pe.j]++;
    g.neighbour[fi] = pe.j;
    g.shift[fi] = pe.s;
    g.neighbour[fj] = pe.i;
    g.shift[fj] = -pe.s;
  }
}

}  // namespace thicken::analysis::detail
