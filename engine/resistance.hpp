#pragma once
// The resistance matrix of the dissipative forces, R (6N x 6N, symmetric positive semi-definite):
// pairwise regularised lubrication (model.md §1.1: the force pass's LubricationLaw, differentiated)
// plus the diagonal Stokes drag. The lubrication forces are linear in the velocities V = (v_i, w_i), so
//   F_lub(V') = F_lub(V) - R_lub (V' - V)
// for any two velocity fields at the same positions; the implicit and overdamped integrators rely on
// that identity. Unknowns are ordered 6 i + (vx vy vz wx wy wz) in storage order.
#include <Eigen/Sparse>

#include <cstdint>
#include <vector>

#include "engine/lees_edwards.hpp"
#include "engine/lubrication_law.hpp"
#include "engine/pair_list.hpp"
#include "engine/particles.hpp"
#include "engine/physics.hpp"
#include "engine/stress.hpp"

namespace thicken {

using SparseRowMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor, int>;

class ResistanceMatrix {
 public:
  explicit ResistanceMatrix(const Physics& phys) : ph_(phys), lub_(phys) {}

  // A = diag_t (translational diagonal) + diag_r (rotational) + scale * R_lub at the current
  // positions. The sparsity pattern (one 6x6 block per list pair and per particle) is rebuilt only
  // when the pair list was rebuilt; values are refilled every call.
  void assemble(const Particles& p, const Box& box, const PairList& list, double diag_t, double diag_r, double scale);

  const SparseRowMatrix& matrix() const { return a_; }

  // Sum over pairs of sym(dr (x) F_i) for the lubrication forces of the velocity field u (6 per
  // particle, storage order) alone, F_lub(V + u) - F_lub(V) = -R_lub u, at the positions of the last
  // assemble: the change of the lubrication virial when the velocities change by u (not divided by
  // the volume). The same convention as the force pass: dr = x_j - x_i, F_i the force on i.
  Stress lubrication_virial(const PairList& list, const double* u) const;

 private:
  void build_pattern(std::size_t n, const PairList& list);
  void pair_coefficients(const Particles& p, const Box& box, const PairList& list);

  Physics ph_;
  LubricationLaw lub_;
  SparseRowMatrix a_;
  std::int64_t pattern_builds_ = -1;  // list.builds the pattern belongs to
  std::size_t pattern_pairs_ = 0;
  // Per particle, its blocks in ascending column order: the neighbour's index and which pair it is
  // (pair q, with the particle as first member: +q+1; as second: -(q+1); the diagonal block: 0).
  std::vector<std::int32_t> block_start_, block_col_, block_pair_;
  // Per pair: unit vector n from first to second, its resistances (zero beyond the lubrication
  // cutoff) and the distance r.
  struct PairCoefficients {
    Vec3 n;
    LubricationResistance resistance;
    double r;
  };
  std::vector<PairCoefficients> coef_;
};

}  // namespace thicken
