#include "engine/pair_list.hpp"
#include "engine/parallel.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <omp.h>

namespace thicken {

namespace {

inline int cell_index(double v, double width, int n) {
  int c = static_cast<int>(v / width);
  return c < 0 ? 0 : (c >= n ? n - 1 : c);
}

}  // namespace

void PairListBuilder::rebuild(Particles& p, const Box& box, double r_list, double strain, PairList& list) {
  // Collect the springs of current contacts by tag before the particle order changes.
  history_.clear();
  for (std::size_t i = 0; i + 1 < list.row.size(); ++i)
    for (std::int32_t q = list.row[i]; q < list.row[i + 1]; ++q) {
      if (list.hx[q] == 0 && list.hy[q] == 0 && list.hz[q] == 0) continue;
      const std::int32_t ti = p.tag[i], tj = p.tag[list.col[q]];
      const double sgn = ti < tj ? 1.0 : -1.0;
      history_.push_back({std::min(ti, tj), std::max(ti, tj), sgn * list.hx[q], sgn * list.hy[q], sgn * list.hz[q]});
    }

  list.r_list = r_list;
  for (int d = 0; d < 3; ++d) nc_[d] = static_cast<int>(std::floor(box.L[d] / r_list));
  const bool cells = nc_[0] >= 3 && nc_[1] >= 3 && nc_[2] >= 3;
  if (cells) {
    sort_into_cells(p, box, r_list);
    find_pairs(p, box, list);
  } else {
    find_pairs_brute(p, box, list);  // tiny boxes: a 3-cell stencil would count images twice
  }
  build_transpose(p.size(), list);

  const std::size_t np = list.pairs();
  for (auto* v : {&list.hx, &list.hy, &list.hz}) v->assign(np, 0.0);
  // Each contact's spring back onto its pair in the new list: a few per cent of the pairs, each
  // found by a binary search of its row (tags are 0 .. n-1, see Particles).
  if (!history_.empty()) {
    position_.resize(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) position_[p.tag[i]] = static_cast<std::int32_t>(i);
    for (const History& h : history_) {
      const std::int32_t a = position_[h.lo], b = position_[h.hi];
      // The pair is in the row of the lower position, or of the higher one across the z boundary.
      const auto find = [&](std::int32_t i, std::int32_t j) -> std::int64_t {
        const auto first = list.col.begin() + list.row[i], last = list.col.begin() + list.row[i + 1];
        const auto it = std::lower_bound(first, last, j);
        return it == last || *it != j ? -1 : it - list.col.begin();
      };
      std::int32_t i = std::min(a, b), j = std::max(a, b);
      std::int64_t q = find(i, j);
      if (q < 0) std::swap(i, j), q = find(i, j);
      if (q < 0) continue;  // the pair moved out of the list range: its contact had opened
      const double sgn = p.tag[i] < p.tag[j] ? 1.0 : -1.0;
      list.hx[q] = sgn * h.hx, list.hy[q] = sgn * h.hy, list.hz[q] = sgn * h.hz;
    }
  }
  derive(p.tag, list);
  for (std::size_t i = 0; i < p.size(); ++i) p.dx[i] = p.dy[i] = p.dz[i] = 0.0;
  list.built_strain = strain;
  ++list.builds;
}

void PairListBuilder::derive(std::span<const std::int32_t> tag, PairList& list) const {
  set_spring_flags(list);
  set_row_maps(tag.size(), list);
  if (noise_keys_) {
    set_noise_keys(tag, list);
  } else {
    list.noise_key = {}, list.noise_flip = {};
  }
  const std::size_t np = list.pairs();
  list.given.resize(6 * np);  // read only where the pass wrote it
}

void set_row_maps(std::size_t n, PairList& list) {
  list.pair_row.resize(list.col.size());
  list.giver_lo.assign(n, static_cast<std::int32_t>(n));
  list.giver_hi.assign(n, -1);
  list.after_lo.assign(n, static_cast<std::int32_t>(n));
  for (std::size_t i = 0; i + 1 < list.row.size(); ++i)
    for (std::int32_t q = list.row[i]; q < list.row[i + 1]; ++q) {
      const std::int32_t j = list.col[q], row = static_cast<std::int32_t>(i);
      list.pair_row[q] = row;
      if (row < j) {
        list.giver_lo[j] = std::min(list.giver_lo[j], row);
        list.giver_hi[j] = std::max(list.giver_hi[j], row);
      } else {
        list.after_lo[j] = std::min(list.after_lo[j], row);
      }
    }
  list.after_slot.assign(n, -1);
  list.after_count = 0;
  for (std::size_t j = 0; j < n; ++j)
    if (list.after_lo[j] < static_cast<std::int32_t>(n)) list.after_slot[j] = list.after_count++;
}

void set_noise_keys(std::span<const std::int32_t> tag, PairList& list) {
  list.noise_key.resize(list.col.size());
  list.noise_flip.resize(list.col.size());
  for (std::size_t i = 0; i + 1 < list.row.size(); ++i)
    for (std::int32_t q = list.row[i]; q < list.row[i + 1]; ++q) {
      const std::int32_t ti = tag[i], tj = tag[list.col[q]];
      list.noise_key[q] = std::uint64_t(static_cast<std::uint32_t>(std::min(ti, tj))) << 32 |
                          static_cast<std::uint32_t>(std::max(ti, tj));
      list.noise_flip[q] = ti > tj;
    }
}

void set_spring_flags(PairList& list) {
  list.spring.resize(list.hx.size());
  for (std::size_t q = 0; q < list.hx.size(); ++q)
    list.spring[q] = list.hx[q] != 0 || list.hy[q] != 0 || list.hz[q] != 0;
}

void PairListBuilder::sort_into_cells(Particles& p, const Box& box, double r_list) {
  const std::size_t n = p.size();
  for (int d = 0; d < 3; ++d) nc_[d] = std::max(1, static_cast<int>(std::floor(box.L[d] / r_list)));
  for (int d = 0; d < 3; ++d) cell_[d] = box.L[d] / nc_[d];
  const std::size_t ncell = static_cast<std::size_t>(nc_[0]) * nc_[1] * nc_[2];
  cell_of_.resize(n);
  cell_start_.assign(ncell + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const int cx = cell_index(p.x[i], cell_[0], nc_[0]);
    const int cy = cell_index(p.y[i], cell_[1], nc_[1]);
    const int cz = cell_index(p.z[i], cell_[2], nc_[2]);
    cell_of_[i] = (cz * nc_[1] + cy) * nc_[0] + cx;
    ++cell_start_[cell_of_[i] + 1];
  }
  std::partial_sum(cell_start_.begin(), cell_start_.end(), cell_start_.begin());
  // Counting sort, stable: equal cells keep their previous relative order, so it is deterministic.
  order_.resize(n);
  std::vector<std::int32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) order_[fill[cell_of_[i]]++] = static_cast<std::int32_t>(i);
  p.permute(order_);
}

void PairListBuilder::find_pairs(const Particles& p, const Box& box, PairList& list) const {
  const auto n = static_cast<std::int64_t>(p.size());
  const double r2max = list.r_list * list.r_list;
  const double rl = list.r_list;
  const int ncx = nc_[0], ncy = nc_[1], ncz = nc_[2];
  list.row.assign(n + 1, 0);

  // Visits the candidate j of particle i: j > i, except across the z boundary, where the top
  // layer of cells lists its pairs with the bottom layer (j < i). So every layer of cells lists
  // half its own pairs and those with the layer above, and a split of the rows by their pairs
  // gives the threads equal numbers of particles too. (With j > i throughout, the bottom layer
  // would list the pairs with both its neighbouring layers and the top layer with neither.)
  // Rows that cross the z boundary look at the x range shifted by the LE offset (model.md §4,
  // "moving neighbours"); x ranges come from i's own x, so at most 3 cells each, and each cell once.
  // Cell indices wrap by compare and add: the integer divisions of % cost more than the distances.
  const double inv_cell_x = 1.0 / cell_[0];
  auto visit = [&](std::int64_t i, auto&& emit) {
    const double xi = p.x[i], yi = p.y[i], zi = p.z[i];
    const int cy = cell_index(yi, cell_[1], ncy), cz = cell_index(zi, cell_[2], ncz);
    const auto j_first = static_cast<std::int32_t>(i + 1);
    // Candidates j in [j0, j1); emit(j, in) is called for all and stores or counts those in range,
    // without a branch on the distance (about one candidate in eight is kept).
    const auto scan = [&](std::int32_t j0, std::int32_t j1) {
      for (std::int32_t j = j0; j < j1; ++j) {
        double ddx = p.x[j] - xi, ddy = p.y[j] - yi, ddz = p.z[j] - zi;
        box.minimum_image(ddx, ddy, ddz);
        emit(j, ddx * ddx + ddy * ddy + ddz * ddz < r2max);
      }
    };
    for (int dz = -1; dz <= 1; ++dz) {
      int czn = cz + dz;
      double shift = 0.0;
      std::int32_t j_min = j_first;
      if (czn < 0) {
        continue;  // the top layer lists these pairs
      } else if (czn >= ncz) {
        czn -= ncz;
        shift = -box.offset;  // j's image above sits at x_j + offset
        j_min = 0;            // the bottom layer's particles, all before i
      }
      const int xlo = static_cast<int>(std::floor((xi + shift - rl) * inv_cell_x));
      const int xhi = static_cast<int>(std::floor((xi + shift + rl) * inv_cell_x));
      const int nx = std::min(xhi - xlo + 1, ncx);
      const int cx0 = (xlo % ncx + ncx) % ncx;
      // The x cells of one (y, z) row are consecutive, and so are their particles: one range of j,
      // or two where the x range wraps.
      const int wrapped = std::max(0, cx0 + nx - ncx);
      for (int dy = -1; dy <= 1; ++dy) {
        int cyn = cy + dy;
        cyn = cyn < 0 ? cyn + ncy : (cyn >= ncy ? cyn - ncy : cyn);
        const std::int32_t* start = cell_start_.data() + (czn * ncy + cyn) * ncx;
        scan(std::max(start[cx0], j_min), start[cx0 + nx - wrapped]);
        if (wrapped > 0) scan(std::max(start[0], j_min), start[wrapped]);
      }
    }
  };

  // One visit per particle: each thread keeps its rows (a contiguous range of i) in its own buffer,
  // then copies them to their place in col once every row's length is known.
  const int nthreads = n >= kParallelMinParticles ? omp_get_max_threads() : 1;
  if (static_cast<int>(rows_of_thread_.size()) < nthreads) rows_of_thread_.resize(nthreads);
  // Each buffer sized from the list this build replaces (much the same pairs), or for a first build
  // from 1.2 x the pairs of an ideal gas at this density, so that at 1e6 the buffers hold some 1.1 x
  // 4 bytes per pair rather than what growing by steps would leave.
  const double ideal = 0.5 * static_cast<double>(n) * static_cast<double>(n) / (box.L[0] * box.L[1] * box.L[2]) *
                       (4.0 / 3.0) * 3.141592653589793 * rl * rl * rl;
  const std::size_t expected = list.col.empty() ? static_cast<std::size_t>(1.2 * ideal) : list.col.size();
  const std::size_t guess = expected / static_cast<std::size_t>(nthreads) * 11 / 10 + 1024;
#pragma omp parallel num_threads(nthreads)
  {
    const int t = omp_get_thread_num(), nt = omp_get_num_threads();
    const std::int64_t i0 = n * t / nt, i1 = n * (t + 1) / nt;
    HugePageVector<std::int32_t>& buf = rows_of_thread_[t];
    if (buf.size() < guess) buf.resize(guess);
    std::size_t at = 0;  // buf[0, at): this thread's rows so far
    for (std::int64_t i = i0; i < i1; ++i) {
      const std::size_t row_start = at;
      // Every candidate is stored at the next free slot, which only advances for a kept one: one
      // slot beyond the kept ones is always there for the rejected candidate that may follow.
      visit(i, [&](std::int32_t j, bool in) {
        if (at + 1 >= buf.size()) buf.resize(buf.size() + buf.size() / 4 + 1024);
        buf[at] = j, at += in;
      });
      std::sort(buf.begin() + static_cast<std::ptrdiff_t>(row_start), buf.begin() + static_cast<std::ptrdiff_t>(at));
      list.row[i + 1] = static_cast<std::int32_t>(at - row_start);
    }
#pragma omp barrier
#pragma omp single
    {
      std::partial_sum(list.row.begin(), list.row.end(), list.row.begin());
      list.col.resize(list.row[n]);
    }  // implicit barrier: row and col are ready
    std::copy(buf.begin(), buf.begin() + static_cast<std::ptrdiff_t>(at), list.col.begin() + list.row[i0]);
  }
}

void PairListBuilder::find_pairs_brute(const Particles& p, const Box& box, PairList& list) const {
  const std::size_t n = p.size();
  const double r2max = list.r_list * list.r_list;
  list.row.assign(n + 1, 0);
  list.col.clear();
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      double ddx = p.x[j] - p.x[i], ddy = p.y[j] - p.y[i], ddz = p.z[j] - p.z[i];
      box.minimum_image(ddx, ddy, ddz);
      if (ddx * ddx + ddy * ddy + ddz * ddz < r2max) list.col.push_back(static_cast<std::int32_t>(j));
    }
    list.row[i + 1] = static_cast<std::int32_t>(list.col.size());
  }
}

void PairListBuilder::build_transpose(std::size_t n, PairList& list) const {
  list.trow.assign(n + 1, 0);
  for (std::int32_t j : list.col) ++list.trow[j + 1];
  std::partial_sum(list.trow.begin(), list.trow.end(), list.trow.begin());
  list.tpair.resize(list.col.size());
  std::vector<std::int32_t> fill(list.trow.begin(), list.trow.end() - 1);
  for (std::size_t q = 0; q < list.col.size(); ++q) list.tpair[fill[list.col[q]]++] = static_cast<std::int32_t>(q);
}

}  // namespace thicken
