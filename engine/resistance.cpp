#include "engine/resistance.hpp"
#include "engine/fast_log.hpp"
#include "engine/parallel.hpp"

#include <algorithm>
#include <cmath>

namespace thicken {

namespace {

struct Block3 {
  double m[3][3];
};

// The four 3x3 blocks of one pair seen from one member: rows (v, w) of that member, columns (v, w)
// of itself (self = true) or of the other member. sign = +1 for the first member (n points from it
// to the other), -1 for the second. With A = a_sq nn + a_sh (I - nn), B = a a_sh [n]x,
// W = a^2 a_sh (I - nn), Q = a_pu (I - nn):
//   self:  [[A, -sB], [sB, W + Q]]      other: [[-A, -sB], [-sB, W - Q]]
// which is what the force pass computes (F_i = A dv + a a_sh [n]x (w_i + w_j), T_i = a [n]x F_shear
// - a_pu (I - nn)(w_i - w_j)), differentiated with respect to the velocities and negated.
void pair_block(const double* c, double sign, bool self, double a, double out[6][6]) {
  const double n[3] = {c[0], c[1], c[2]};
  const double a_sq = c[3], a_sh = c[4], a_pu = c[5];
  const double cross[3][3] = {{0, -n[2], n[1]}, {n[2], 0, -n[0]}, {-n[1], n[0], 0}};
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) {
      const double nn = n[r] * n[k];
      const double proj = (r == k ? 1.0 : 0.0) - nn;
      const double A = a_sq * nn + a_sh * proj;
      const double B = sign * a * a_sh * cross[r][k];
      const double W = a * a * a_sh * proj, Q = a_pu * proj;
      if (self) {
        out[r][k] = A, out[r][3 + k] = -B, out[3 + r][k] = B, out[3 + r][3 + k] = W + Q;
      } else {
        out[r][k] = -A, out[r][3 + k] = -B, out[3 + r][k] = -B, out[3 + r][3 + k] = W - Q;
      }
    }
}

}  // namespace

void ResistanceMatrix::build_pattern(std::size_t n, const PairList& list) {
  const std::size_t np = list.pairs();
  std::vector<std::int32_t> first(np);
  for (std::size_t i = 0; i < n; ++i)
    for (std::int32_t q = list.row[i]; q < list.row[i + 1]; ++q) first[q] = static_cast<std::int32_t>(i);

  block_start_.assign(n + 1, 0);
  block_col_.clear();
  block_pair_.clear();
  block_col_.reserve(n + 2 * np);
  block_pair_.reserve(n + 2 * np);
  std::vector<std::pair<std::int32_t, std::int32_t>> row;  // (column particle, pair code)
  for (std::size_t i = 0; i < n; ++i) {
    row.clear();
    row.emplace_back(static_cast<std::int32_t>(i), 0);
    for (std::int32_t q = list.row[i]; q < list.row[i + 1]; ++q) row.emplace_back(list.col[q], q + 1);
    for (std::int32_t k = list.trow[i]; k < list.trow[i + 1]; ++k) {
      const std::int32_t q = list.tpair[k];
      row.emplace_back(first[q], -(q + 1));
    }
    std::sort(row.begin(), row.end());
    for (const auto& [col, code] : row) block_col_.push_back(col), block_pair_.push_back(code);
    block_start_[i + 1] = static_cast<std::int32_t>(block_col_.size());
  }

  const std::int64_t dim = 6 * static_cast<std::int64_t>(n);
  const std::int64_t nnz = 36 * static_cast<std::int64_t>(block_col_.size());
  a_ = SparseRowMatrix(dim, dim);
  a_.resizeNonZeros(nnz);
  int* outer = a_.outerIndexPtr();
  int* inner = a_.innerIndexPtr();
  for (std::size_t i = 0; i < n; ++i) {
    const std::int32_t b0 = block_start_[i], nb = block_start_[i + 1] - b0;
    for (int r = 0; r < 6; ++r) {
      const std::int64_t base = 36LL * b0 + 6LL * nb * r;
      outer[6 * i + r] = static_cast<int>(base);
      for (std::int32_t b = 0; b < nb; ++b)
        for (int c = 0; c < 6; ++c) inner[base + 6 * b + c] = 6 * block_col_[b0 + b] + c;
    }
  }
  outer[dim] = static_cast<int>(nnz);
  pattern_builds_ = list.builds;
  pattern_pairs_ = np;
}

void ResistanceMatrix::pair_coefficients(const Particles& p, const Box& box, const PairList& list) {
  const auto n = static_cast<std::int64_t>(p.size());
  coef_.assign(kCoef * list.pairs(), 0.0);
  if (!ph_.lubrication) return;
  const double a = ph_.radius, inv_a = 1.0 / a, cut2 = ph_.cutoff * ph_.cutoff;
#pragma omp parallel for schedule(static) if (n >= kParallelMinParticles)
  for (std::int64_t i = 0; i < n; ++i) {
    for (std::int32_t q = list.row[i]; q < list.row[i + 1]; ++q) {
      const std::int32_t j = list.col[q];
      double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i], dz = p.z[j] - p.z[i];
      box.minimum_image(dx, dy, dz);
      const double r2 = dx * dx + dy * dy + dz * dz;
      if (r2 >= cut2) continue;
      // The same expressions as the force pass (engine/pair_forces.cpp), so R is its exact Jacobian.
      const double r = std::sqrt(r2), inv_r = 1.0 / r;
      const double overlap = 2 * a - r;
      const double xi = lubrication_xi(-overlap * inv_a, ph_.lub_gap_shift(), ph_.lub_delta);
      const double X = 1.0 / xi;
      const double Lg = 0.0 - log_branch_free(std::min(xi, 1.0));
      double* c = &coef_[kCoef * q];
      c[0] = dx * inv_r, c[1] = dy * inv_r, c[2] = dz * inv_r;
      c[3] = ph_.c_squeeze * X + (ph_.squeeze_log ? ph_.c_squeeze * 0.9 * Lg : 0.0);
      c[4] = ph_.c_shear * Lg;
      c[5] = ph_.c_pump * Lg;
      c[6] = r;
    }
  }
}

void ResistanceMatrix::assemble(const Particles& p, const Box& box, const PairList& list, double diag_t,
                                double diag_r, double scale) {
  const std::size_t n = p.size();
  if (pattern_builds_ != list.builds || pattern_pairs_ != list.pairs() || a_.rows() != 6 * std::int64_t(n))
    build_pattern(n, list);
  pair_coefficients(p, box, list);
  const double a = ph_.radius;
  double* val = a_.valuePtr();
  const auto ni = static_cast<std::int64_t>(n);
#pragma omp parallel for schedule(static) if (ni >= kParallelMinParticles)
  for (std::int64_t i = 0; i < ni; ++i) {
    const std::int32_t b0 = block_start_[i], nb = block_start_[i + 1] - b0;
    double diag[6][6] = {};
    std::int32_t diag_at = -1;
    for (std::int32_t b = 0; b < nb; ++b) {
      const std::int32_t code = block_pair_[b0 + b];
      double blk[6][6] = {};
      if (code == 0) {
        diag_at = b;
        continue;
      }
      const std::int32_t q = code > 0 ? code - 1 : -code - 1;
      const double sign = code > 0 ? 1.0 : -1.0;
      const double* c = &coef_[kCoef * q];
      pair_block(c, sign, false, a, blk);
      double self[6][6];
      pair_block(c, sign, true, a, self);
      for (int r = 0; r < 6; ++r)
        for (int k = 0; k < 6; ++k) diag[r][k] += self[r][k];
      for (int r = 0; r < 6; ++r)
        for (int k = 0; k < 6; ++k) val[36LL * b0 + 6LL * nb * r + 6 * b + k] = scale * blk[r][k];
    }
    for (int r = 0; r < 6; ++r)
      for (int k = 0; k < 6; ++k)
        val[36LL * b0 + 6LL * nb * r + 6 * diag_at + k] =
            scale * diag[r][k] + (r == k ? (r < 3 ? diag_t : diag_r) : 0.0);
  }
}

Stress ResistanceMatrix::lubrication_virial(const PairList& list, const double* u) const {
  // F_i = A (v_j - v_i) + a a_sh n x (w_i + w_j): the first member's translational rows of the pair's
  // blocks (pair_block), negated. Serial, in pair order: the same sum for any thread count.
  Stress s{};
  const double a = ph_.radius;
  const std::size_t n = list.row.empty() ? 0 : list.row.size() - 1;
  for (std::size_t i = 0; i < n; ++i) {
    const double* ui = u + 6 * i;
    for (std::int32_t q = list.row[i]; q < list.row[i + 1]; ++q) {
      const double* c = &coef_[kCoef * std::size_t(q)];
      const double a_sq = c[3], a_sh = c[4];
      if (a_sq == 0.0 && a_sh == 0.0) continue;  // beyond the cutoff
      const double* uj = u + 6 * std::size_t(list.col[q]);
      const double nx = c[0], ny = c[1], nz = c[2], r = c[6];
      const double dvx = uj[0] - ui[0], dvy = uj[1] - ui[1], dvz = uj[2] - ui[2];
      const double sx = ui[3] + uj[3], sy = ui[4] + uj[4], sz = ui[5] + uj[5];
      const double vn = dvx * nx + dvy * ny + dvz * nz;
      const double tx = dvx - vn * nx + a * (ny * sz - nz * sy);
      const double ty = dvy - vn * ny + a * (nz * sx - nx * sz);
      const double tz = dvz - vn * nz + a * (nx * sy - ny * sx);
      add_virial(s, r * nx, r * ny, r * nz, a_sq * vn * nx + a_sh * tx, a_sq * vn * ny + a_sh * ty,
                 a_sq * vn * nz + a_sh * tz);
    }
  }
  return s;
}

}  // namespace thicken
