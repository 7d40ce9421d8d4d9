#include "engine/dissipative_integrator.hpp"
#include "engine/errors.hpp"
#include "engine/parallel.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace thicken {

DissipativeIntegrator::DissipativeIntegrator(const Physics& phys, std::uint64_t seed)
    : ph_(phys),
      seed_(seed),
      inertial_(phys.scheme == Scheme::implicit),
      noise_(seed, NoiseConsumer::particle, phys.gaussian_noise),
      resistance_(phys) {
  if (ph_.thermal) {
    // Euler-Maruyama force noise 2 kT zeta / dt per component. In the inertial theta step a drag
    // mode relaxes as v' (1 + theta c) = v (1 - (1 - theta) c) + xi dt/m with c = zeta dt/m, whose
    // stationary variance is kT/m / (1 + (2 theta - 1) c/2): the factor restores <m v'^2> = kT.
    const double ct = ph_.zeta * ph_.dt / ph_.mass, cr = ph_.zeta_r * ph_.dt / ph_.inertia;
    const double ft = inertial_ ? 1 + (2 * ph_.theta - 1) * ct / 2 : 1.0;
    const double fr = inertial_ ? 1 + (2 * ph_.theta - 1) * cr / 2 : 1.0;
    noise_t_ = std::sqrt(2 * ph_.kT * ph_.zeta / ph_.dt * ft);
    noise_r_ = std::sqrt(2 * ph_.kT * ph_.zeta_r / ph_.dt * fr);
  }
  cg_.setTolerance(ph_.tolerance);
  cg_.setMaxIterations(ph_.max_iterations);
  if (ph_.direct_solver) ldlt_ = std::make_unique<Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>>();
}

DissipativeIntegrator::DissipativeIntegrator(const DissipativeIntegrator& o) : DissipativeIntegrator(o.ph_, o.seed_) {
  previous_ = o.previous_;
  stats_ = o.stats_;
}

void DissipativeIntegrator::right_hand_side(const Particles& p, std::uint64_t step, const double* brownian) {
  const auto n = static_cast<std::int64_t>(p.size());
  b_.resize(6 * n);
  const double rate = ph_.rate, wflow = ph_.omega_flow_y(), zeta = ph_.zeta, zeta_r = ph_.zeta_r;
  const bool thermal = ph_.thermal;
  double* b = b_.data();
#pragma omp parallel for schedule(static) if (n >= kParallelMinParticles)
  for (std::int64_t i = 0; i < n; ++i) {
    double* bi = b + 6 * i;
    if (brownian) {  // the Brownian forces alone: the pair noise given, the drag noise below
      for (int k = 0; k < 6; ++k) bi[k] = brownian[6 * i + k];
    } else {
      bi[0] = p.fx[i] - zeta * (p.vx[i] - rate * p.z[i]);
      bi[1] = p.fy[i] - zeta * p.vy[i];
      bi[2] = p.fz[i] - zeta * p.vz[i];
      bi[3] = p.tx[i] - zeta_r * p.wx[i];
      bi[4] = p.ty[i] - zeta_r * (p.wy[i] - wflow);
      bi[5] = p.tz[i] - zeta_r * p.wz[i];
    }
    if (thermal) {
      double g[8];
      noise_.unit8(step, static_cast<std::uint32_t>(p.tag[i]), 0, g);
      for (int k = 0; k < 3; ++k) bi[k] += noise_t_ * g[k], bi[3 + k] += noise_r_ * g[3 + k];
    }
  }
}

const Eigen::VectorXd& DissipativeIntegrator::solve(const Particles& p, const Box& box, const PairList& list,
                                                    std::uint64_t step) {
  const auto n = static_cast<std::int64_t>(p.size());
  const double th = ph_.theta;
  const double diag_t = (inertial_ ? ph_.mass / ph_.dt : 0.0) + th * ph_.zeta;
  const double diag_r = (inertial_ ? ph_.inertia / ph_.dt : 0.0) + th * ph_.zeta_r;
  resistance_.assemble(p, box, list, diag_t, diag_r, th);
  right_hand_side(p, step, nullptr);
  const SparseRowMatrix& a = resistance_.matrix();
  if (ldlt_) {
    if (ldlt_pattern_ != list.builds) {
      ldlt_->analyzePattern(Eigen::SparseMatrix<double>(a));
      ldlt_pattern_ = list.builds;
    }
    ldlt_->factorize(Eigen::SparseMatrix<double>(a));
    if (ldlt_->info() != Eigen::Success)
      throw NumericalError(
          fmt::format("step {}: the resistance matrix is not positive definite (LDLT failed); "
                      "check drag.eta0 > 0",
                      step));
  } else {
    cg_.compute(a);
  }
  // Warm start from the last step's dV, matched by tag (the list build reorders particles). With
  // noise dV is mostly the new draw, so the start is zero.
  guess_.setZero(6 * n);
  const bool warm = !ldlt_ && !ph_.thermal;
  if (warm && previous_.size() == std::size_t(6 * n))
    for (std::int64_t i = 0; i < n; ++i)
      for (int k = 0; k < 6; ++k) guess_[6 * i + k] = previous_[6 * std::size_t(p.tag[i]) + k];
  run_solver(step, dv_);
  if (warm) {
    previous_.resize(6 * n);
    for (std::int64_t i = 0; i < n; ++i)
      for (int k = 0; k < 6; ++k) previous_[6 * std::size_t(p.tag[i]) + k] = dv_[6 * i + k];
  }
  return dv_;
}

const Eigen::VectorXd& DissipativeIntegrator::solve_brownian(const Particles& p, const std::vector<double>& pair_noise,
                                                             std::uint64_t step) {
  std::vector<double> none;
  if (pair_noise.empty()) none.assign(6 * p.size(), 0.0);
  right_hand_side(p, step, pair_noise.empty() ? none.data() : pair_noise.data());
  guess_.setZero(6 * static_cast<std::int64_t>(p.size()));
  run_solver(step, ub_);
  return ub_;
}

void DissipativeIntegrator::run_solver(std::uint64_t step, Eigen::VectorXd& x) {
  ++stats_.solves;
  if (ldlt_) {
    x = ldlt_->solve(b_);
    return;
  }
  x = cg_.solveWithGuess(b_, guess_);
  stats_.iterations += cg_.iterations();
  stats_.max_iterations = std::max<int>(stats_.max_iterations, int(cg_.iterations()));
  stats_.max_error = std::max(stats_.max_error, cg_.error());
  if (cg_.info() != Eigen::Success || !x.allFinite())
    throw NumericalError(
        fmt::format("step {}: conjugate gradient did not reach integrator.tolerance {:.3g} in "
                    "{} iterations (residual {:.3g}); raise integrator.max_iterations or "
                    "reduce integrator.dt (now {:.3g})",
                    step, ph_.tolerance, cg_.iterations(), cg_.error(), ph_.dt));
}

double DissipativeIntegrator::move(Particles& p, const Box& box, const Eigen::VectorXd& dv) {
  const auto n = static_cast<std::int64_t>(p.size());
  const double dt = ph_.dt, rate = ph_.rate;
  double max_d2 = 0.0;
  bool finite = true;
#pragma omp parallel for schedule(static) reduction(max : max_d2) reduction(&& : finite) if (n >= kParallelMinParticles)
  for (std::int64_t i = 0; i < n; ++i) {
    const double* d = dv.data() + 6 * i;
    double vx = p.vx[i] + d[0];
    const double vy = p.vy[i] + d[1], vz = p.vz[i] + d[2];
    p.wx[i] += d[3], p.wy[i] += d[4], p.wz[i] += d[5];
    double x = p.x[i] + dt * vx, y = p.y[i] + dt * vy, z = p.z[i] + dt * vz;
    p.dx[i] += dt * (vx - rate * p.z[i]), p.dy[i] += dt * vy, p.dz[i] += dt * vz;
    box.wrap(x, y, z, vx);
    p.x[i] = x, p.y[i] = y, p.z[i] = z;
    p.vx[i] = vx, p.vy[i] = vy, p.vz[i] = vz;
    max_d2 = std::max(max_d2, p.dx[i] * p.dx[i] + p.dy[i] * p.dy[i] + p.dz[i] * p.dz[i]);
    finite = finite && std::isfinite(vx + vy + vz + p.wx[i] + p.wy[i] + p.wz[i]);
  }
  finite_ = finite;
  return std::sqrt(max_d2);
}

}  // namespace thicken
