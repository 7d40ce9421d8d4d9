#include "engine/simulation.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include <omp.h>

#include "engine/errors.hpp"
#include "engine/fused_step.hpp"
#include "engine/overlap_limit.hpp"

namespace thicken {

Simulation::Simulation(const Scene& scene, const InitialState& init)
    : scene_(scene),
      phys_(make_physics(scene)),
      builder_(phys_.lubrication && phys_.lubrication_noise),
      forces_(pass_physics(phys_), scene.system.seed),
      integrator_(phys_, scene.system.seed) {
  box_.set_lengths(init.L[0], init.L[1], init.L[2]);
  box_.rate = phys_.rate;
  strain0_ = init.strain;
  box_.set_strain(strain0_);
  if (phys_.scheme != Scheme::verlet) dissipative_.emplace(phys_, scene.system.seed);
  if (phys_.exact_pair_dissipation) pair_dissipation_.emplace(phys_, scene.system.seed);
  if (phys_.boundary_noise && phys_.lubrication_noise) boundary_noise_.emplace(phys_, scene.system.seed);
  r_list_ = phys_.cutoff + phys_.skin;
  if (box_.L[2] <= 2 * r_list_ || box_.L[0] <= 2 * r_list_ || box_.L[1] <= 2 * r_list_)
    throw InputError(
        fmt::format("{}: system.L: the box ({:.4g} x {:.4g} x {:.4g}) must exceed twice the "
                    "interaction range plus skin ({:.4g})",
                    scene.source, box_.L[0], box_.L[1], box_.L[2], 2 * r_list_));
  const std::size_t n = init.x.size();
  p_.resize(n);
  const bool has_v = init.vx.size() == n;
  const bool has_w = init.wx.size() == n;
  for (std::size_t i = 0; i < n; ++i) {
    double x = init.x[i], y = init.y[i], z = init.z[i];
    double vx = has_v ? init.vx[i] : 0.0;
    // Wrapping first, so the affine start velocity uses the wrapped height.
    box_.wrap(x, y, z, vx);
    p_.x[i] = x, p_.y[i] = y, p_.z[i] = z;
    p_.vx[i] = has_v ? vx : phys_.rate * z;
    p_.vy[i] = has_v ? init.vy[i] : 0.0;
    p_.vz[i] = has_v ? init.vz[i] : 0.0;
    p_.wx[i] = has_w ? init.wx[i] : 0.0;
    p_.wy[i] = has_w ? init.wy[i] : phys_.omega_flow_y();
    p_.wz[i] = has_w ? init.wz[i] : 0.0;
  }
  refresh();
}

void Simulation::compute_forces(double spring_dt, bool want_stress, bool noise, PassPrologue* prologue) {
  last_ = forces_.compute(p_, box_, list_, step_, spring_dt, want_stress, noise, prologue);
  if (!last_.computed) return;  // the prologue stopped the pass
  if (boundary_noise_ && noise) boundary_noise_->apply(p_, box_, list_, step_);
  if (!external_.empty())
    for (std::size_t i = 0; i < p_.size(); ++i)
      if (auto it = external_.find(p_.tag[i]); it != external_.end())
        p_.fx[i] += it->second[0], p_.fy[i] += it->second[1], p_.fz[i] += it->second[2];
}

void Simulation::set_external_force(std::int32_t tag, double fx, double fy, double fz) {
  const std::array<double, 3> old = external_.count(tag) ? external_[tag] : std::array<double, 3>{0, 0, 0};
  external_[tag] = {fx, fy, fz};
  for (std::size_t i = 0; i < p_.size(); ++i)
    if (p_.tag[i] == tag) p_.fx[i] += fx - old[0], p_.fy[i] += fy - old[1], p_.fz[i] += fz - old[2];
}

void Simulation::refresh(bool want_stress, StressByTerm* stress) {
  builder_.rebuild(p_, box_, r_list_, strain(), list_);
  compute_forces(0.0, want_stress);
  check(last_);
  if (want_stress && stress) {
    add_pair_stress(last_, *stress);
    Stress k{};
    VerletIntegrator::kinetic_sum(p_, phys_.rate, phys_.mass, k);
    for (int c = 0; c < 6; ++c) stress->term[KINETIC][c] -= k[c] / box_.volume();
  }
}

void Simulation::step(bool want_stress, StressByTerm* stress) {
  if (dissipative_) return step_dissipative(want_stress, stress);
  Stress kinetic{};
  ++step_;
  if (pair_dissipation_) {
    // B D: the closing kick, then the exact normal dashpots at x_n, the list and the box still
    // theirs; the integrator below opens the step without a closing kick (docs/numerics.md).
    if (!first_) integrator_.close_step(p_);
    StressByTerm d;
    const bool tally = want_stress && stress;
    pair_dissipation_->apply(p_, box_, list_, step_, tally ? &d : nullptr);
    if (tally) stress->add(d, 1.0 / box_.volume());
  }
  time_ = time0_ + static_cast<double>(step_ - step0_) * phys_.dt;
  box_.set_strain(strain());
  // The integrator's step inside the force pass's region (fused_step.hpp): one fork per step, and
  // each core advances the particles it then computes. The same numbers as the two run in turn.
  integrator_.prepare(static_cast<std::int64_t>(p_.size()), want_stress, omp_get_max_threads());
  AdvanceThenPass advance(integrator_, p_, box_, {step_, first_ || pair_dissipation_.has_value(), want_stress},
                          {strain() - list_.built_strain, r_list_, phys_.skin});
  compute_forces(phys_.dt, want_stress, true, &advance);
  const double max_d = integrator_.finish(want_stress ? &kinetic : nullptr);
  first_ = false;
  check_velocities(integrator_.finite());
  finish_step(max_d, want_stress, stress, kinetic, last_.computed);
}

void Simulation::step_dissipative(bool want_stress, StressByTerm* stress) {
  // The kinetic part belongs to the velocities the step starts from; a massless system has none.
  Stress kinetic{};
  if (want_stress && phys_.scheme == Scheme::implicit)
    VerletIntegrator::kinetic_sum(p_, phys_.rate, phys_.mass, kinetic);
  ++step_;
  // Brownian overdamped dynamics with a configuration-dependent R needs the midpoint scheme for the
  // drift kT div(R^-1); without noise or without lubrication one solve per step is enough.
  const bool midpoint = phys_.scheme == Scheme::overdamped && phys_.thermal && phys_.lubrication;
  if (midpoint) {
    // Its stress is that of the state it starts from, with the drift (midpoint_move).
    StressByTerm own;
    const bool tally = want_stress && stress;
    const double max_d = midpoint_move(tally ? &own : nullptr);
    first_ = false;
    check_velocities(dissipative_->finite());
    finish_step(max_d, false, nullptr, kinetic);
    if (tally) stress->add(own);
    return;
  }
  const Eigen::VectorXd& dv = dissipative_->solve(p_, box_, list_, step_);  // at the old positions
  time_ = time0_ + static_cast<double>(step_ - step0_) * phys_.dt;
  box_.set_strain(strain());
  const double max_d = dissipative_->move(p_, box_, dv);
  first_ = false;
  check_velocities(dissipative_->finite());
  finish_step(max_d, want_stress, stress, kinetic);
}

void Simulation::finish_step(double max_d, bool want_stress, StressByTerm* stress, const Stress& kinetic,
                             bool forces_done) {
  if (!forces_done) {
    if (PairListBuilder::needs_rebuild(max_d, strain() - list_.built_strain, r_list_, phys_.skin))
      builder_.rebuild(p_, box_, r_list_, strain(), list_);
    compute_forces(phys_.dt, want_stress);
  }
  check(last_);
  if (want_stress && stress) {
    add_pair_stress(last_, *stress);
    for (int c = 0; c < 6; ++c) stress->term[KINETIC][c] -= kinetic[c] / box_.volume();
  }
}

double Simulation::midpoint_move(StressByTerm* stress) {
  // LF-DEM's midpoint scheme: U0 at x_n, a trial move to x~ = x_n + dt U0, U1 at x~ with the same
  // Brownian forces F_B, then x_{n+1} = x_n + dt (U0 + U1)/2. p_.f holds F(x_n) with this step's noise.
  const Particles start = p_;
  const HugePageVector<double> hx = list_.hx, hy = list_.hy, hz = list_.hz;
  const Eigen::VectorXd dv0 = dissipative_->solve(p_, box_, list_, step_);
  // The pairwise Brownian forces at x_n are what remains after the same pass without noise; with a
  // stress wanted, that pass gives the pair virials at x_n too.
  std::vector<double> brownian;
  if (phys_.lubrication_noise || stress) compute_forces(0.0, stress != nullptr, false);
  if (phys_.lubrication_noise) {
    brownian.resize(6 * p_.size());
    for (std::size_t i = 0; i < p_.size(); ++i) {
      double* b = &brownian[6 * i];
      b[0] = start.fx[i] - p_.fx[i], b[1] = start.fy[i] - p_.fy[i], b[2] = start.fz[i] - p_.fz[i];
      b[3] = start.tx[i] - p_.tx[i], b[4] = start.ty[i] - p_.ty[i], b[5] = start.tz[i] - p_.tz[i];
    }
  }
  // The stress (docs/numerics.md, "Overdamped Brownian stress"): the virials at x_n with the
  // lubrication at the non-Brownian velocity U0 - U_B, U_B = R^-1 F_B, and the Brownian stress
  // (S_B(x~) - S_B(x_n))/2, S_B = the lubrication virial of U_B.
  const double inv_v = 1.0 / box_.volume();
  Stress sb0{};
  if (stress) {
    add_pair_stress(last_, *stress);  // contact, friction and lubrication at (x_n, V)
    sb0 = dissipative_->lubrication_virial(list_, dissipative_->solve_brownian(p_, brownian, step_));
    const Stress to_u0 = dissipative_->lubrication_virial(list_, dv0);
    for (int c = 0; c < 6; ++c) stress->term[LUBRICATION][c] += (to_u0[c] - sb0[c]) * inv_v;
  }
  time_ = time0_ + static_cast<double>(step_ - step0_) * phys_.dt;
  box_.set_strain(strain());
  dissipative_->move(p_, box_, dv0);
  compute_forces(phys_.dt, false, false);
  if (!brownian.empty())
    for (std::size_t i = 0; i < p_.size(); ++i) {
      const double* b = &brownian[6 * i];
      p_.fx[i] += b[0], p_.fy[i] += b[1], p_.fz[i] += b[2];
      p_.tx[i] += b[3], p_.ty[i] += b[4], p_.tz[i] += b[5];
    }
  // The same drag noise too: the corrector solves with this step's counter again.
  const Eigen::VectorXd dv = dv0 + 0.5 * dissipative_->solve(p_, box_, list_, step_);
  if (stress) {
    const Stress sb1 = dissipative_->lubrication_virial(list_, dissipative_->solve_brownian(p_, brownian, step_));
    for (int c = 0; c < 6; ++c) stress->term[BROWNIAN][c] += 0.5 * (sb1[c] - sb0[c]) * inv_v;
  }
  p_ = start;
  list_.hx = hx, list_.hy = hy, list_.hz = hz;
  set_spring_flags(list_);
  return dissipative_->move(p_, box_, dv);
}

void Simulation::restore_state(const SimulationState& st) {
  if (st.particles.size() != p_.size())
    throw InputError(fmt::format("checkpoint holds {} particles, the scene {}", st.particles.size(), p_.size()));
  p_ = st.particles;
  list_ = st.pairs;
  builder_.derive(p_.tag, list_);
  if (pair_dissipation_) pair_dissipation_->forget_colours();
  step_ = st.step, step0_ = st.step0, time_ = st.time, time0_ = st.time0, strain0_ = st.strain0, first_ = st.first;
  box_.set_strain(strain());
}

void Simulation::set_time_step(double dt) {
  if (!first_ && phys_.scheme == Scheme::verlet) integrator_.close_step(p_);
  first_ = true;  // the next step opens with the new dt without a closing kick
  phys_.dt = dt;
  forces_ = PairForces(pass_physics(phys_), scene_.system.seed);
  if (boundary_noise_) boundary_noise_.emplace(phys_, scene_.system.seed);
  integrator_ = VerletIntegrator(phys_, scene_.system.seed);
  if (dissipative_) dissipative_.emplace(phys_, scene_.system.seed);
  if (pair_dissipation_) pair_dissipation_.emplace(phys_, scene_.system.seed);
  time0_ = time_;
  step0_ = step_;
}

void Simulation::set_rate(double rate) {
  if (rate == phys_.rate) return;
  if (phys_.scheme != Scheme::verlet || pair_dissipation_)
    throw std::logic_error(
        "set_rate: stress control steps with integrator.type = \"verlet\", explicit pair dissipation");
  // strain = strain0 + rate time goes on continuously from now: the offset integrates the rate.
  strain0_ += (phys_.rate - rate) * time_;
  phys_.rate = rate;
  if (phys_.rotation_towards_flow) phys_.drag_spin_y = 0.5 * rate;
  box_.rate = rate;
  box_.set_strain(strain());
  // The drag's flow, the image velocity jump and the pair modes' flow all read the rate from their
  // copy of the physics; none holds state between steps (noise is keyed by step and tag).
  forces_ = PairForces(pass_physics(phys_), scene_.system.seed);
  if (boundary_noise_) boundary_noise_.emplace(phys_, scene_.system.seed);
  integrator_ = VerletIntegrator(phys_, scene_.system.seed);
}

void Simulation::add_pair_stress(const PairForceResult& r, StressByTerm& s) const {
  const double inv_v = 1.0 / box_.volume();
  for (int t = 0; t < NTERMS; ++t)
    if (is_pair_term(t))
      for (int c = 0; c < 6; ++c) s.term[t][c] += r.virial.term[t][c] * inv_v;
  // LAMMPS' FLD one-body stresslet RS0 E per sphere, RS0 = (20/3) pi eta0 a^3 (validation only):
  // 2.5 phi in eta_r, Einstein's term, tallied with lubrication as pair_lubricate.cpp does.
  if (phys_.one_body_stresslet && phys_.lubrication) {
    const double a = phys_.radius, rs0 = 20.0 / 3.0 * M_PI * phys_.eta0 * a * a * a;
    s.term[LUBRICATION][XZ] += double(p_.size()) * inv_v * rs0 * 0.5 * phys_.rate;
  }
}

void Simulation::check_velocities(bool finite) const {
  if (!finite)
    throw NumericalError(
        fmt::format("step {}, strain {:.6g}: a velocity became NaN or Inf; reduce integrator.dt "
                    "(now {:.3g})",
                    step_, strain(), phys_.dt));
}

void Simulation::check(const PairForceResult& r) const {
  if (!r.finite)
    throw NumericalError(
        fmt::format("step {}, strain {:.6g}: a force became NaN or Inf; reduce integrator.dt "
                    "(now {:.3g})",
                    step_, strain(), phys_.dt));
  if (r.max_overlap > kOverlapLimit)
    throw NumericalError(
        fmt::format("step {}, strain {:.6g}: particles {} and {} overlap by {:.3g} d (limit {}); "
                    "reduce integrator.dt (now {:.3g}) or raise contact.k0",
                    step_, strain(), r.worst_i, r.worst_j, r.max_overlap, kOverlapLimit, phys_.dt));
}

bool Simulation::particle_virials(std::vector<double>& out) const {
  if (!forces_.has_pair_virials()) return false;
  const std::vector<double>& w = forces_.pair_virials();
  out.assign(6 * p_.size(), 0.0);
  for (std::size_t q = 0; q < list_.pairs(); ++q) {  // in pair order: the same sum for any thread count
    const std::size_t i = 6 * std::size_t(p_.tag[list_.pair_row[q]]), j = 6 * std::size_t(p_.tag[list_.col[q]]);
    for (int c = 0; c < 6; ++c) {
      const double half = 0.5 * w[6 * q + c];
      out[i + c] += half, out[j + c] += half;
    }
  }
  return true;
}

void Simulation::state_in_tag_order(std::vector<double>& out, int what) const {
  const std::size_t n = p_.size();
  out.resize(3 * n);
  const HugePageVector<double>* src[3][3] = {{&p_.x, &p_.y, &p_.z}, {&p_.vx, &p_.vy, &p_.vz}, {&p_.wx, &p_.wy, &p_.wz}};
  const HugePageVector<double>* load[3][3] = {
      {nullptr, nullptr, nullptr}, {&p_.fx, &p_.fy, &p_.fz}, {&p_.tx, &p_.ty, &p_.tz}};
  // Between Verlet steps the stored velocities still lack the closing half kick (BAOAB's last B):
  // add it, so that what is reported is the full-step velocity.
  const double kick = what == 1 ? 0.5 * phys_.dt / phys_.mass : 0.5 * phys_.dt / phys_.inertia;
  for (std::size_t i = 0; i < n; ++i)
    for (int d = 0; d < 3; ++d)
      out[3 * p_.tag[i] + d] =
          (*src[what][d])[i] + (what == 0 || first_ || dissipative_ ? 0.0 : kick * (*load[what][d])[i]);
}

}  // namespace thicken
