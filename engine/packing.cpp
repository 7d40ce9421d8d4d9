// Initial packings (model.md section 7 item 2): random positions at the target phi, diameters
// inflated by `inflate`, harmonic overlap energy minimised with FIRE (Bitzek et al., PRL 97, 170201,
// 2006) until no pair overlaps by more than half the tolerance with the true diameter.
//
// Determinism: positions come from a counter-based Philox stream (key = seed, counter = particle),
// every particle sums its force over its own full neighbour row (fixed order, no atomics), sums over
// particles are taken per fixed-size chunk and then added in chunk order, and max/min reductions are
// order independent. So the result is bitwise the same for any thread count.
#include "engine/packing.hpp"

#include <Random123/philox.h>
#include <fmt/core.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "engine/errors.hpp"

namespace thicken {
namespace {

// Sums over particles are per chunk of this many, then over chunks in order: thread-count independent.
constexpr std::int64_t kChunk = 1024;
constexpr std::int64_t kParticlesPerThread = 16384;
// Philox key word 2: keeps the packing stream apart from other consumers of the same seed.
constexpr std::uint64_t kPackingConsumer = 0x5041434B;  // "PACK"
// Verlet skin of the neighbour list (in d): larger means fewer rebuilds but longer rows.
constexpr double kSkin = 0.25;

// FIRE constants of Bitzek et al., except dt_max: with m = 1, k = 1 the stiffest modes of a crowded
// start (omega ~ 5) are only stable for dt < 0.4, but those modes die out early and FIRE halves dt
// whenever the motion goes uphill; dt_max = 0.5 saved ~20 % of the iterations at phi = 0.60.
constexpr double kDtStart = 0.05, kDtMax = 0.5, kFInc = 1.1, kFDec = 0.5, kAlphaStart = 0.1, kFAlpha = 0.99;
constexpr int kNMin = 5;
// Stall detection: if the worst true overlap has not dropped by kImprove within kWindow iterations,
// the inflation is too large for this phi (the inflated system is jammed): shrink it.
constexpr int kWindow = 1000;
constexpr double kImprove = 0.98, kShrink = 0.5;

double uniform01(std::uint64_t u) { return static_cast<double>(u >> 11) * 0x1.0p-53; }

// Branch-free minimum image for a difference of two wrapped (or slightly drifted) coordinates.
inline double min_image(double d, double L, double inv_L) { return d - L * std::rint(d * inv_L); }

// Uniform cell grid over the periodic cube; falls back to all pairs when fewer than 3 cells fit
// (then the 27-cell stencil would visit a cell twice).
struct CellGrid {
  int nc = 0;
  bool all_pairs = true;
  double scale = 0.0;  // nc / L

  CellGrid(std::int64_t n, double L, double cutoff) {
    const auto fit = static_cast<std::int64_t>(std::floor(L / cutoff));
    // Cap the cell count near 2 N so a dilute box does not allocate a huge empty grid.
    const auto cap = std::max<std::int64_t>(3, static_cast<std::int64_t>(std::ceil(std::cbrt(2.0 * n))));
    if (fit >= 3 && n > 64) {
      nc = static_cast<int>(std::min(fit, cap));
      all_pairs = false;
      scale = nc / L;
    }
  }
  std::int64_t cells() const { return all_pairs ? 1 : std::int64_t(nc) * nc * nc; }
  int coord(double w) const { return std::min(nc - 1, static_cast<int>(w * scale)); }
  std::int64_t index(int ix, int iy, int iz) const { return (std::int64_t(iz) * nc + iy) * nc + ix; }
};

// Sorts wrapped positions into cell order (stable counting sort) and visits candidate neighbours.
struct CellList {
  CellGrid grid;
  std::vector<std::int64_t> start;  // particles of cell c are [start[c], start[c+1]) after sorting
  std::vector<std::int64_t> cell;   // cell of each (sorted) particle
  std::int64_t n = 0;

  CellList(std::int64_t n_, double L, double cutoff) : grid(n_, L, cutoff), n(n_) {}

  // Returns order with sorted[k] = old[order[k]]; r is interleaved xyz, already wrapped.
  std::vector<std::int64_t> sort(const std::vector<double>& r, int threads) {
    std::vector<std::int64_t> order(n);
    cell.assign(n, 0);
    start.assign(grid.cells() + 1, 0);
    if (grid.all_pairs) {
      for (std::int64_t i = 0; i < n; ++i) order[i] = i;
      start[1] = n;
      return order;
    }
    std::vector<std::int64_t> c(n);
#pragma omp parallel for num_threads(threads) schedule(dynamic, 4096)
    for (std::int64_t i = 0; i < n; ++i)
      c[i] = grid.index(grid.coord(r[3 * i]), grid.coord(r[3 * i + 1]), grid.coord(r[3 * i + 2]));
    // Serial counting sort: O(N) and keeps the previous relative order within a cell.
    for (std::int64_t i = 0; i < n; ++i) ++start[c[i] + 1];
    for (std::size_t k = 1; k < start.size(); ++k) start[k] += start[k - 1];
    std::vector<std::int64_t> fill(start.begin(), start.end() - 1);
    for (std::int64_t i = 0; i < n; ++i) {
      const std::int64_t k = fill[c[i]]++;
      order[k] = i;
      cell[k] = c[i];
    }
    return order;
  }

  // Calls fn(j) for every j != i in the 27 cells around i's cell, in a fixed order.
  template <class Fn>
  void for_candidates(std::int64_t i, Fn&& fn) const {
    if (grid.all_pairs) {
      for (std::int64_t j = 0; j < n; ++j)
        if (j != i) fn(j);
      return;
    }
    const int nc = grid.nc;
    const std::int64_t c = cell[i];
    const int ix = static_cast<int>(c % nc), iy = static_cast<int>((c / nc) % nc),
              iz = static_cast<int>(c / (std::int64_t(nc) * nc));
    for (int dz = -1; dz <= 1; ++dz) {
      const int cz = (iz + dz + nc) % nc;
      for (int dy = -1; dy <= 1; ++dy) {
        const int cy = (iy + dy + nc) % nc;
        for (int dx = -1; dx <= 1; ++dx) {
          const std::int64_t cc = grid.index((ix + dx + nc) % nc, cy, cz);
          for (std::int64_t j = start[cc]; j < start[cc + 1]; ++j)
            if (j != i) fn(j);
        }
      }
    }
  }
};

void wrap_positions(std::vector<double>& r, double L, double inv_L, int threads) {
  const auto m = static_cast<std::int64_t>(r.size());
#pragma omp parallel for num_threads(threads) schedule(dynamic, 8192)
  for (std::int64_t k = 0; k < m; ++k) {
    // Rounding of r / L can leave w just below 0 or at exactly L; both fixed so that w is in [0, L).
    double w = r[k] - L * std::floor(r[k] * inv_L);
    if (w < 0.0) w += L;
    if (w >= L) w -= L;
    r[k] = w;
  }
}

// FIRE relaxation of soft spheres of diameter dc in a periodic cube, state in cell order.
class Relaxation {
 public:
  Relaxation(std::int64_t n, double L, double list_cutoff, int threads)
      : n_(n),
        L_(L),
        inv_L_(1.0 / L),
        rlist_(list_cutoff),
        threads_(threads),
        cells_(n, L, list_cutoff),
        r_(3 * n),
        v_(3 * n, 0.0),
        f_(3 * n, 0.0),
        id_(n),
        chunks_((n + kChunk - 1) / kChunk) {}

  std::vector<double>& positions() { return r_; }
  std::vector<std::int64_t>& ids() { return id_; }
  std::int64_t list_builds() const { return builds_; }

  // Wraps, re-sorts into cell order (for cache locality of the neighbour rows) and rebuilds the
  // full neighbour list within rlist; row order is fixed by the cell stencil and the sorted order.
  void rebuild() {
    ++builds_;
    wrap_positions(r_, L_, inv_L_, threads_);
    const std::vector<std::int64_t> order = cells_.sort(r_, threads_);
    permute3(r_, order);
    permute3(v_, order);
    {
      std::vector<std::int64_t> tmp(n_);
      for (std::int64_t k = 0; k < n_; ++k) tmp[k] = id_[order[k]];
      id_.swap(tmp);
    }
    r0_ = r_;
    build_list();
  }

  // One pass over cells: every particle of a cell sees the same candidates (its 27 cells, with the
  // periodic shift of each cell known, so no minimum image is needed here). Each fixed block of
  // cells fills its own buffer; buffers are concatenated in block order, so the list is the same
  // for any thread count.
  void build_list() {
    const double rl2 = rlist_ * rlist_;
    offset_.assign(n_ + 1, 0);
    if (cells_.grid.all_pairs) {
      neighbour_.clear();
      for (std::int64_t i = 0; i < n_; ++i) {
        for (std::int64_t j = 0; j < n_; ++j)
          if (j != i && distance2(i, j) < rl2) neighbour_.push_back(static_cast<std::int32_t>(j));
        offset_[i + 1] = static_cast<std::int64_t>(neighbour_.size());
      }
      return;
    }
    const CellGrid& g = cells_.grid;
    const std::vector<std::int64_t>& start = cells_.start;
    const std::int64_t ncells = g.cells();
    // Fixed blocks of cells (independent of the thread count), handed out dynamically so that a
    // thread preempted on a shared machine does not hold up the others.
    const std::int64_t nblocks = std::clamp<std::int64_t>(n_ / 2048, 1, ncells);
    block_buf_.resize(nblocks);
    block_used_.assign(nblocks, 0);
#pragma omp parallel num_threads(threads_)
    {
      std::vector<double> cx, cy, cz;
      std::vector<std::int32_t> cj;
      const int nc = g.nc;
#pragma omp for schedule(dynamic, 1)
      for (std::int64_t blk = 0; blk < nblocks; ++blk) {
        std::vector<std::int32_t>& buf = block_buf_[blk];  // first `used` entries are valid
        std::size_t used = 0;
        const std::int64_t c_begin = ncells * blk / nblocks, c_end = ncells * (blk + 1) / nblocks;
        int ix = static_cast<int>(c_begin % nc), iy = static_cast<int>((c_begin / nc) % nc),
            iz = static_cast<int>(c_begin / (std::int64_t(nc) * nc));
        for (std::int64_t c = c_begin; c < c_end; ++c, ++ix) {
          if (ix == nc) {  // running cell coordinates, c = (iz nc + iy) nc + ix
            ix = 0;
            if (++iy == nc) iy = 0, ++iz;
          }
          if (start[c] == start[c + 1]) continue;
          // The 27 cells in a fixed order, each with its periodic image shift (no integer division
          // here: with ~2 particles per cell, index arithmetic would cost more than the distances).
          std::int64_t cell27[27];
          double shift27[27][3];
          std::size_t m = 0;
          int q = 0;
          for (int dz = -1; dz <= 1; ++dz) {
            const int kz = iz + dz, wz = kz < 0 ? nc - 1 : (kz >= nc ? 0 : kz);
            const double sz = kz < 0 ? -L_ : (kz >= nc ? L_ : 0.0);
            for (int dy = -1; dy <= 1; ++dy) {
              const int ky = iy + dy, wy = ky < 0 ? nc - 1 : (ky >= nc ? 0 : ky);
              const double sy = ky < 0 ? -L_ : (ky >= nc ? L_ : 0.0);
              for (int dx = -1; dx <= 1; ++dx, ++q) {
                const int kx = ix + dx, wx = kx < 0 ? nc - 1 : (kx >= nc ? 0 : kx);
                cell27[q] = g.index(wx, wy, wz);
                shift27[q][0] = kx < 0 ? -L_ : (kx >= nc ? L_ : 0.0);
                shift27[q][1] = sy;
                shift27[q][2] = sz;
                m += static_cast<std::size_t>(start[cell27[q] + 1] - start[cell27[q]]);
              }
            }
          }
          if (cj.size() < m) cx.resize(m), cy.resize(m), cz.resize(m), cj.resize(m);
          {
            double *px = cx.data(), *py = cy.data(), *pz = cz.data();
            std::int32_t* pj = cj.data();
            std::size_t k = 0;
            for (q = 0; q < 27; ++q)
              for (std::int64_t j = start[cell27[q]]; j < start[cell27[q] + 1]; ++j, ++k) {
                px[k] = r_[3 * j] + shift27[q][0];
                py[k] = r_[3 * j + 1] + shift27[q][1];
                pz[k] = r_[3 * j + 2] + shift27[q][2];
                pj[k] = static_cast<std::int32_t>(j);
              }
          }
          for (std::int64_t i = start[c]; i < start[c + 1]; ++i) {
            const double xi = r_[3 * i], yi = r_[3 * i + 1], zi = r_[3 * i + 2];
            // Branch-free append: write every candidate, advance only for a neighbour.
            if (buf.size() < used + m) buf.resize(std::max(2 * buf.size(), used + m));
            std::size_t pos = used;
            const double *px = cx.data(), *py = cy.data(), *pz = cz.data();
            const std::int32_t* pj = cj.data();
            std::int32_t* out = buf.data();
            for (std::size_t k = 0; k < m; ++k) {
              const double dx = px[k] - xi, dy = py[k] - yi, dz = pz[k] - zi;
              out[pos] = pj[k];
              pos += (dx * dx + dy * dy + dz * dz < rl2) & (pj[k] != i);
            }
            offset_[i + 1] = static_cast<std::int64_t>(pos - used);
            used = pos;
          }
        }
        block_used_[blk] = used;
      }  // implicit barrier: all rows counted
#pragma omp single
      {
        for (std::int64_t i = 0; i < n_; ++i) offset_[i + 1] += offset_[i];
        neighbour_.resize(offset_[n_]);
      }
      // Block blk's rows start at the first particle of its first cell.
#pragma omp for schedule(dynamic, 1)
      for (std::int64_t blk = 0; blk < nblocks; ++blk) {
        const std::int64_t first = start[ncells * blk / nblocks];
        std::copy(block_buf_[blk].begin(), block_buf_[blk].begin() + static_cast<std::ptrdiff_t>(block_used_[blk]),
                  neighbour_.begin() + offset_[first]);
      }
    }
  }

  struct Sums {
    double power = 0.0, f2 = 0.0, v2 = 0.0;  // F.v, |F|^2, |v|^2 over all particles
    double min_r2 = 0.0;                     // smallest squared distance over the listed pairs
  };

  // Harmonic repulsion (dc - r) along the line of centres for every listed pair with r < dc.
  Sums forces(double dc) {
    partial_.assign(3 * chunks_, 0.0);
    double min_r2 = std::numeric_limits<double>::infinity();
#pragma omp parallel for num_threads(threads_) schedule(dynamic, 1) reduction(min : min_r2)
    for (std::int64_t c = 0; c < chunks_; ++c) {
      double p = 0.0, f2 = 0.0, v2 = 0.0;
      const std::int64_t end = std::min(n_, (c + 1) * kChunk);
      for (std::int64_t i = c * kChunk; i < end; ++i) {
        const double xi = r_[3 * i], yi = r_[3 * i + 1], zi = r_[3 * i + 2];
        double fx = 0.0, fy = 0.0, fz = 0.0;
        for (std::int64_t k = offset_[i]; k < offset_[i + 1]; ++k) {
          const std::int64_t j = neighbour_[k];
          const double dx = min_image(r_[3 * j] - xi, L_, inv_L_);
          const double dy = min_image(r_[3 * j + 1] - yi, L_, inv_L_);
          const double dz = min_image(r_[3 * j + 2] - zi, L_, inv_L_);
          const double r2 = dx * dx + dy * dy + dz * dz;
          min_r2 = std::min(min_r2, r2);
          if (r2 > 0.0) [[likely]] {
            // Branch-free in r < dc (about half the listed pairs are in the skin, and a
            // mispredicted branch costs more than the sqrt and division).
            const double s = std::max(dc / std::sqrt(r2) - 1.0, 0.0);
            fx -= s * dx;
            fy -= s * dy;
            fz -= s * dz;
          } else {
            // Coincident centres (measure zero): push apart along x, direction set by identity.
            fx += id_[i] < id_[j] ? -dc : dc;
          }
        }
        f_[3 * i] = fx;
        f_[3 * i + 1] = fy;
        f_[3 * i + 2] = fz;
        const double* vi = &v_[3 * i];
        p += fx * vi[0] + fy * vi[1] + fz * vi[2];
        f2 += fx * fx + fy * fy + fz * fz;
        v2 += vi[0] * vi[0] + vi[1] * vi[1] + vi[2] * vi[2];
      }
      partial_[3 * c] = p;
      partial_[3 * c + 1] = f2;
      partial_[3 * c + 2] = v2;
    }
    Sums s;
    for (std::int64_t c = 0; c < chunks_; ++c) {  // chunk order: independent of thread count
      s.power += partial_[3 * c];
      s.f2 += partial_[3 * c + 1];
      s.v2 += partial_[3 * c + 2];
    }
    s.min_r2 = min_r2;
    return s;
  }

  // One FIRE step from the forces just computed: mix v towards F, adapt dt and alpha, and on
  // uphill motion (F.v < 0) step half back and stop (the FIRE 2.0 correction of Guenole et al.
  // 2020); then semi-implicit Euler. Rebuilds the list when a particle moved more than skin / 2.
  void fire_step(const Sums& s) {
    const double dt_old = dt_;
    double a = 1.0 - alpha_, b = s.f2 > 0.0 ? alpha_ * std::sqrt(s.v2 / s.f2) : 0.0, back = 0.0;
    if (s.power >= 0.0) {  // = 0 at the start, when v = 0
      if (++n_positive_ > kNMin) {
        dt_ = std::min(dt_ * kFInc, kDtMax);
        alpha_ *= kFAlpha;
      }
    } else {
      n_positive_ = 0;
      dt_ *= kFDec;
      alpha_ = kAlphaStart;
      back = 0.5 * dt_old;
      a = 0.0;
      b = 0.0;
    }
    const double dt = dt_;
    double max_d2 = 0.0;
#pragma omp parallel for num_threads(threads_) schedule(dynamic, 2048) reduction(max : max_d2)
    for (std::int64_t i = 0; i < n_; ++i) {
      double d2 = 0.0;
      for (std::int64_t k = 3 * i; k < 3 * i + 3; ++k) {
        const double x = r_[k] - back * v_[k];
        const double v = a * v_[k] + b * f_[k] + dt * f_[k];
        r_[k] = x + dt * v;
        v_[k] = v;
        const double d = r_[k] - r0_[k];
        d2 += d * d;
      }
      max_d2 = std::max(max_d2, d2);
    }
    const double half_skin = 0.5 * (rlist_ - dc_list_);
    if (max_d2 > half_skin * half_skin) rebuild();
  }

  void reset_velocities() {
    std::fill(v_.begin(), v_.end(), 0.0);
    alpha_ = kAlphaStart;
    n_positive_ = 0;
  }
  void set_list_diameter(double dc) { dc_list_ = dc; }

 private:
  double distance2(std::int64_t i, std::int64_t j) const {
    const double dx = min_image(r_[3 * j] - r_[3 * i], L_, inv_L_);
    const double dy = min_image(r_[3 * j + 1] - r_[3 * i + 1], L_, inv_L_);
    const double dz = min_image(r_[3 * j + 2] - r_[3 * i + 2], L_, inv_L_);
    return dx * dx + dy * dy + dz * dz;
  }
  void permute3(std::vector<double>& a, const std::vector<std::int64_t>& order) const {
    std::vector<double> tmp(a.size());
#pragma omp parallel for num_threads(threads_) schedule(dynamic, 4096)
    for (std::int64_t k = 0; k < n_; ++k)
      for (int d = 0; d < 3; ++d) tmp[3 * k + d] = a[3 * order[k] + d];
    a.swap(tmp);
  }

  std::int64_t n_;
  double L_, inv_L_, rlist_, dc_list_ = 1.0;
  int threads_;
  CellList cells_;
  std::vector<double> r_, v_, f_, r0_;  // interleaved xyz, cell order
  std::vector<std::int64_t> id_;        // draw index of each sorted particle
  std::vector<std::int64_t> offset_;    // neighbour row of i: neighbour_[offset_[i] .. offset_[i+1])
  std::vector<std::int32_t> neighbour_;
  std::vector<std::vector<std::int32_t>> block_buf_;  // list build: rows of each cell block
  std::vector<std::size_t> block_used_;
  std::int64_t chunks_;
  std::vector<double> partial_;
  std::int64_t builds_ = 0;
  double dt_ = kDtStart, alpha_ = kAlphaStart;
  int n_positive_ = 0;
};

int resolve_threads(int threads) { return threads > 0 ? threads : std::max(1, omp_get_max_threads()); }

}  // namespace

double packing_box_length(std::int64_t N, double phi) {
  if (N < 1 || !(phi > 0.0))
    throw InputError(fmt::format("packing: need N >= 1 and phi > 0 (got N = {}, phi = {})", N, phi));
  return std::cbrt(static_cast<double>(N) * std::numbers::pi / (6.0 * phi));
}

Packing make_packing(std::int64_t N, double L, std::uint64_t seed, const PackingOptions& opts) {
  PackingReport report;
  return make_packing(N, L, seed, opts, report);
}

Packing make_packing(std::int64_t N, double L, std::uint64_t seed, const PackingOptions& opts, PackingReport& report) {
  if (N < 1 || N > std::numeric_limits<std::int32_t>::max())
    throw InputError(fmt::format("packing: N = {} out of range [1, 2^31)", N));
  if (!(L > 0.0) || !std::isfinite(L)) throw InputError(fmt::format("packing: box edge L = {} must be > 0", L));
  const double phi = static_cast<double>(N) * std::numbers::pi / 6.0 / (L * L * L);
  if (phi > kRandomClosePacking)
    throw InputError(fmt::format("packing: phi = {:.4f} is above random close packing ({}); choose phi <= 0.60", phi,
                                 kRandomClosePacking));
  const double tol = opts.min_distance_tolerance;
  if (!(tol > 0.0 && tol <= 0.1))
    throw InputError(fmt::format("packing: min_distance_tolerance = {} must be in (0, 0.1]", tol));
  if (!(opts.inflate >= 0.0 && opts.inflate <= 0.1))
    throw InputError(fmt::format("packing: inflate = {} must be in [0, 0.1]", opts.inflate));
  if (opts.max_iterations < 1 || opts.threads < 0)
    throw InputError("packing: max_iterations must be >= 1 and threads >= 0");
  // Minimum image must pick the only interacting copy: L > 2 x (interaction range).
  if (L < 2.0 * (1.0 + opts.inflate))
    throw InputError(fmt::format("packing: box edge L = {} is smaller than twice the inflated diameter {}", L,
                                 2.0 * (1.0 + opts.inflate)));
  // At most one thread per kParticlesPerThread: below that, the two barriers per FIRE iteration
  // cost more than the work once the machine is loaded (N = 13500 ran 3x slower on 2 threads than
  // on 1 with other jobs running). Safe: the result does not depend on the thread count.
  const int threads = static_cast<int>(
      std::min<std::int64_t>(resolve_threads(opts.threads), (N + kParticlesPerThread - 1) / kParticlesPerThread));

  double inflate = opts.inflate;
  double dc = 1.0 + inflate;
  Relaxation relax(N, L, dc + kSkin, threads);
  relax.set_list_diameter(dc);

  // Uniform random centres: Philox4x64 keyed by (seed, consumer), counter = particle index.
  {
    using Rng = r123::Philox4x64;
    const Rng rng;
    const Rng::key_type key = {{seed, kPackingConsumer}};
    std::vector<double>& r = relax.positions();
    std::vector<std::int64_t>& id = relax.ids();
#pragma omp parallel for num_threads(threads) schedule(static)
    for (std::int64_t i = 0; i < N; ++i) {
      const Rng::ctr_type ctr = {{static_cast<std::uint64_t>(i), 0, 0, 0}};
      const Rng::ctr_type u = rng(ctr, key);
      for (int d = 0; d < 3; ++d) r[3 * i + d] = L * uniform01(u[d]);
      id[i] = i;
    }
  }
  relax.rebuild();

  const double target = 0.5 * tol;  // margin below the promised tolerance
  double best = std::numeric_limits<double>::infinity();
  std::int64_t last_progress = 0;
  std::int64_t it = 0;
  Relaxation::Sums s;
  for (;; ++it) {
    s = relax.forces(dc);
    const double overlap = s.min_r2 < 1.0 ? 1.0 - std::sqrt(s.min_r2) : 0.0;
    if (overlap <= target) break;
    if (it >= opts.max_iterations) {
      const double lower = std::min(phi - 0.02, 0.60);
      throw InputError(
          fmt::format("packing: phi = {:.4f} did not converge in {} FIRE iterations (max overlap {:.2e} d, "
                      "tolerance {:.1e} d); try a lower phi such as {:.2f} or a larger max_iterations",
                      phi, opts.max_iterations, overlap, tol, lower));
    }
    if (overlap < kImprove * best) {
      best = overlap;
      last_progress = it;
    } else if (it - last_progress > kWindow && inflate > 0.0) {
      // Stalled: the inflated spheres are jammed at this phi. Shrink the inflation and restart FIRE.
      inflate = inflate * kShrink < 0.05 * tol ? 0.0 : inflate * kShrink;
      dc = 1.0 + inflate;
      relax.reset_velocities();
      best = overlap;
      last_progress = it;
    }
    relax.fire_step(s);
  }

  report.iterations = it;
  report.list_builds = relax.list_builds();
  report.final_inflate = inflate;

  // Back to draw order, wrapped into [0, L).
  std::vector<double>& r = relax.positions();
  wrap_positions(r, L, 1.0 / L, threads);
  const std::vector<std::int64_t>& id = relax.ids();
  Packing out;
  out.L = L;
  out.x.resize(N);
  out.y.resize(N);
  out.z.resize(N);
  for (std::int64_t k = 0; k < N; ++k) {
    out.x[id[k]] = r[3 * k];
    out.y[id[k]] = r[3 * k + 1];
    out.z[id[k]] = r[3 * k + 2];
  }
  // Measured on what is returned (after wrapping), so the report is exactly what callers see.
  report.min_distance = min_pair_distance(out.x, out.y, out.z, L, 1.0 + opts.inflate, threads);
  return out;
}

double min_pair_distance(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& z,
                         double L, double cutoff, int threads) {
  const auto n = static_cast<std::int64_t>(x.size());
  if (y.size() != x.size() || z.size() != x.size() || !(L > 0.0) || !(cutoff > 0.0))
    throw InputError("min_pair_distance: x, y, z must have equal sizes, L and cutoff must be > 0");
  const int nt = resolve_threads(threads);
  const double inv_L = 1.0 / L;
  std::vector<double> r(3 * n);
  for (std::int64_t i = 0; i < n; ++i) {
    r[3 * i] = x[i];
    r[3 * i + 1] = y[i];
    r[3 * i + 2] = z[i];
  }
  wrap_positions(r, L, inv_L, nt);
  // A cutoff beyond L/2 would need more than the nearest image; all pairs with minimum image then.
  CellList cells(n, L, std::min(cutoff, 0.5 * L));
  const std::vector<std::int64_t> order = cells.sort(r, nt);
  std::vector<double> s(3 * n);
  for (std::int64_t k = 0; k < n; ++k)
    for (int d = 0; d < 3; ++d) s[3 * k + d] = r[3 * order[k] + d];
  double min_r2 = cutoff * cutoff;
#pragma omp parallel for num_threads(nt) schedule(dynamic, 1024) reduction(min : min_r2)
  for (std::int64_t i = 0; i < n; ++i) {
    cells.for_candidates(i, [&](std::int64_t j) {
      const double dx = min_image(s[3 * j] - s[3 * i], L, inv_L);
      const double dy = min_image(s[3 * j + 1] - s[3 * i + 1], L, inv_L);
      const double dz = min_image(s[3 * j + 2] - s[3 * i + 2], L, inv_L);
      min_r2 = std::min(min_r2, dx * dx + dy * dy + dz * dz);
    });
  }
  return std::sqrt(min_r2);
}

}  // namespace thicken
