#pragma once
// Integrators that treat the dissipative forces (Stokes drag and pairwise lubrication) implicitly
// (docs/numerics.md, "Implicit and overdamped integration"):
//  - implicit: the semi-implicit step (M/dt + theta R) dV = F(V), V' = V + dV, x' = x + dt V', so
//    that the stable dt is set by the contact springs alone;
//  - overdamped: massless Stokes dynamics R (V' - V) = F(V), i.e. R (U - U_inf) = F_contact +
//    F_brownian + F_lub(U_inf) (LF-DEM's R_FE:E_inf term), x' = x + dt U.
// F(V) holds the pair forces the force pass computed at the stored velocities V (contact, friction,
// lubrication, pair noise), the external forces, the drag -zeta (V - U_inf) and the drag noise; R is
// the exact Jacobian of the lubrication forces plus the drag (engine/resistance.hpp). The sparse
// solve is Eigen's conjugate gradient (Jacobi preconditioner, warm-started) or SimplicialLDLT.
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCholesky>

#include <cstdint>
#include <memory>
#include <vector>

#include "engine/lees_edwards.hpp"
#include "engine/pair_list.hpp"
#include "engine/particles.hpp"
#include "engine/physics.hpp"
#include "engine/resistance.hpp"
#include "engine/stress.hpp"
#include "engine/thermal_noise.hpp"

namespace thicken {

struct SolverStats {
  std::int64_t solves = 0, iterations = 0;  // iterations: CG only
  int max_iterations = 0;
  double max_error = 0.0;  // largest relative residual |b - A x| / |b| reported by CG
};

class DissipativeIntegrator {
 public:
  DissipativeIntegrator(const Physics& phys, std::uint64_t seed);
  // Copies carry the warm start and statistics; the solvers start afresh (they hold references).
  DissipativeIntegrator(const DissipativeIntegrator& o);
  DissipativeIntegrator& operator=(const DissipativeIntegrator&) = delete;

  // Solves for the velocity change dV of step `step` from the forces now in p.f, p.t and the
  // velocities in p.v, p.w, at the current positions. Throws NumericalError if the solver fails.
  const Eigen::VectorXd& solve(const Particles& p, const Box& box, const PairList& list, std::uint64_t step);

  // v += dv, then x += dt v (the non-affine displacement too), wrapped with `box` (at the new
  // time's offset). Returns the largest non-affine displacement since the list build.
  double move(Particles& p, const Box& box, const Eigen::VectorXd& dv);

  // The Brownian velocity U_B = R^-1 F_B at the positions of the last solve: F_B is the pair noise
  // given (6 per particle in storage order; empty = none) plus the drag noise of `step`. Leaves the
  // last solve's dV as it was.
  const Eigen::VectorXd& solve_brownian(const Particles& p, const std::vector<double>& pair_noise, std::uint64_t step);

  // The change of the lubrication virial when the velocities change by dv, at the positions of the
  // last solve (ResistanceMatrix::lubrication_virial; not divided by the volume).
  Stress lubrication_virial(const PairList& list, const Eigen::VectorXd& dv) const {
    return resistance_.lubrication_virial(list, dv.data());
  }

  bool finite() const { return finite_; }
  const SolverStats& stats() const { return stats_; }

 private:
  // b_ = F(V) as in the class comment, or with `brownian` the Brownian forces alone: those pair
  // forces plus the drag noise.
  void right_hand_side(const Particles& p, std::uint64_t step, const double* brownian);
  // x = A^-1 b_ with the matrix of the last solve (CG from guess_, or the LDLT factors).
  void run_solver(std::uint64_t step, Eigen::VectorXd& x);

  Physics ph_;
  std::uint64_t seed_;
  bool inertial_;
  ThermalNoise noise_;
  double noise_t_ = 0.0, noise_r_ = 0.0;  // drag noise force and torque amplitudes
  ResistanceMatrix resistance_;
  Eigen::ConjugateGradient<SparseRowMatrix, Eigen::Lower | Eigen::Upper, Eigen::DiagonalPreconditioner<double>> cg_;
  std::unique_ptr<Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>> ldlt_;
  std::int64_t ldlt_pattern_ = -1;
  Eigen::VectorXd b_, dv_, ub_, guess_;  // ub_: the Brownian velocity (solve_brownian)
  std::vector<double> previous_;         // last dV in tag order: the warm start
  bool finite_ = true;
  SolverStats stats_;
};

}  // namespace thicken
