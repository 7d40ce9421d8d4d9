#include "engine/resistance.hpp"
#include "engine/parallel.hpp"

#include <algorithm>
#include <cmath>

namespace thicken {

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
  coef_.assign(list.pairs(), PairCoefficients{});
  if (!ph_.lubrication) return;
  const double a = ph_.radius;
#pragma omp parallel for schedule(static) if (n >= kParallelMinParticles)
  for (std::int64_t i = 0; i < n; ++i) {
    for (std::int32_t q = list.row[i]; q < list.row[i + 1]; ++q) {
      const std::int32_t j = list.col[q];
      double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i], dz = p.z[j] - p.z[i];
      box.minimum_image(dx, dy, dz);
      const double r2 = dx * dx + dy * dy + dz * dz;
      if (!lub_.acts(r2)) continue;
      // The law and the geometry of the force pass (engine/pair_forces.cpp), so R is its exact Jacobian.
      const double r = std::sqrt(r2), inv_r = 1.0 / r;
      coef_[q] = {{dx * inv_r, dy * inv_r, dz * inv_r}, lub_.resistance(r2, 2 * a - r), r};
    }
  }
}

void ResistanceMatrix::assemble(const Particles& p, const Box& box, const PairList& list, double diag_t, double diag_r,
                                double scale) {
  const std::size_t n = p.size();
  if (pattern_builds_ != list.builds || pattern_pairs_ != list.pairs() || a_.rows() != 6 * std::int64_t(n))
    build_pattern(n, list);
  pair_coefficients(p, box, list);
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
      const PairCoefficients& c = coef_[q];
      lub_.blocks(c.resistance, c.n, sign, false, blk);
      double self[6][6];
      lub_.blocks(c.resistance, c.n, sign, true, self);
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
  // blocks (LubricationLaw::blocks), negated. Serial, in pair order: the same sum for any thread count.
  Stress s{};
  const double a = ph_.radius;
  const std::size_t n = list.row.empty() ? 0 : list.row.size() - 1;
  for (std::size_t i = 0; i < n; ++i) {
    const double* ui = u + 6 * i;
    for (std::int32_t q = list.row[i]; q < list.row[i + 1]; ++q) {
      const PairCoefficients& c = coef_[q];
      if (c.resistance.squeeze == 0.0 && c.resistance.shear == 0.0) continue;  // beyond the cutoff
      const double* uj = u + 6 * std::size_t(list.col[q]);
      const double nx = c.n.x, ny = c.n.y, nz = c.n.z, r = c.r;
      const double dvx = uj[0] - ui[0], dvy = uj[1] - ui[1], dvz = uj[2] - ui[2];
      const double sx = ui[3] + uj[3], sy = ui[4] + uj[4], sz = ui[5] + uj[5];
      const double vn = dvx * nx + dvy * ny + dvz * nz;
      const double tx = dvx - vn * nx + a * (ny * sz - nz * sy);
      const double ty = dvy - vn * ny + a * (nz * sx - nx * sz);
      const double tz = dvz - vn * nz + a * (nx * sy - ny * sx);
      const Vec3 f = LubricationLaw::force_on_i(c.resistance, vn, {tx, ty, tz}, c.n);
      add_virial(s, r * nx, r * ny, r * nz, f.x, f.y, f.z);
    }
  }
  return s;
}

}  // namespace thicken
