#pragma once
// A sheared suspension advancing in time: particles, Lees-Edwards box, pair list, forces, integrator.
// Knows nothing of files or analyses: apps/ drive it step by step and read its state.
#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <vector>

#include "engine/boundary_noise.hpp"
#include "engine/dissipative_integrator.hpp"
#include "engine/integrator.hpp"
#include "engine/lees_edwards.hpp"
#include "engine/pair_dissipation.hpp"
#include "engine/pair_forces.hpp"
#include "engine/pair_list.hpp"
#include "engine/params.hpp"
#include "engine/particles.hpp"
#include "engine/physics.hpp"
#include "engine/stress.hpp"

namespace thicken {

// Where a run starts: a box and positions in tag order; velocities default to the imposed flow.
struct InitialState {
  double L[3] = {0, 0, 0};
  std::vector<double> x, y, z;
  std::vector<double> vx, vy, vz, wx, wy, wz;  // empty = affine flow and Omega
  double strain = 0.0;
};

// Everything a run needs to continue bit for bit (checkpoints): particles in storage order with
// their pending forces, the pair list with its springs, and the clock.
struct SimulationState {
  Particles particles;
  PairList pairs;
  std::uint64_t step = 0, step0 = 0;
  double time = 0, time0 = 0, strain0 = 0;
  bool first = true;
};

class Simulation {
 public:
  Simulation(const Scene& scene, const InitialState& init);

  // Advances one time step. With want_stress, the step's stress is added to *stress: the pair virial
  // of the new state and the kinetic part of the full-step velocities the step starts from (the
  // overdamped Brownian midpoint step: the stress of the state it starts from, with the drift;
  // docs/numerics.md).
  void step(bool want_stress, StressByTerm* stress = nullptr);

  const Physics& physics() const { return phys_; }
  const Box& box() const { return box_; }
  const Particles& particles() const { return p_; }
  const PairList& pairs() const { return list_; }
  const PairForceResult& last_forces() const { return last_; }
  std::uint64_t steps() const { return step_; }
  double time() const { return time_; }
  double strain() const { return strain0_ + phys_.rate * time_; }
  double dt() const { return phys_.dt; }

  // Positions (what = 0), full-step velocities (1) or spins (2) in tag (input) order, 3 per particle.
  void state_in_tag_order(std::vector<double>& out, int what) const;

  // Per-particle stresses of a trajectory frame: request them before a step that computes stress;
  // after it, particle_virials gives per particle (tag order) half the virial sym(dr (x) F) of each of
  // its pairs, all pair terms together (xx yy zz xy xz yz), so that their sum over the particles
  // divided by the volume is the step's pair stress. The kinetic part is left out, and with the
  // implicit and overdamped integrators the solver's lubrication too. False if the last pass made
  // none.
  void request_particle_virials() { forces_.request_pair_virials(); }
  bool particle_virials(std::vector<double>& out) const;

  SimulationState save_state() const { return {p_, list_, step_, step0_, time_, time0_, strain0_, first_}; }
  // Continues from a saved state of a run of the same scene; throws InputError if it does not fit.
  void restore_state(const SimulationState& st);

  // Continues with another time step from the current state (for the dt/2 check): the pending
  // closing half kick is applied with the old dt first, so the velocities stay consistent.
  void set_time_step(double dt);

  // Stress control: the imposed rate from the next step on (verlet, explicit pair dissipation). The
  // strain, and with it the Lees-Edwards offset, goes on from where it stands: it integrates the
  // rate, piecewise constant between calls.
  void set_rate(double rate);

  // A constant force on one particle (by tag), added to its pair forces every step; for driven
  // cross-checks such as two spheres pushed together (model.md §10 item 3).
  // Takes effect at once: the forces already computed for the next step include it.
  void set_external_force(std::int32_t tag, double fx, double fy, double fz);

  // Solver work of the implicit and overdamped integrators (zero for verlet).
  SolverStats solver_stats() const { return dissipative_ ? dissipative_->stats() : SolverStats{}; }

  // Test hook: direct access for tests that set up exact configurations.
  Particles& mutable_particles() { return p_; }
  // Recomputes the pair list and forces for the current state (after tests edit particles).
  void refresh(bool want_stress = false, StressByTerm* stress = nullptr);

 private:
  void step_dissipative(bool want_stress, StressByTerm* stress);
  // After the move: list rebuild if needed and forces at the new state (unless forces_done), checks,
  // the step's stress.
  void finish_step(double max_d, bool want_stress, StressByTerm* stress, const Stress& kinetic,
                   bool forces_done = false);
  // The overdamped Brownian step; with stress, adds the stress of the state it starts from.
  double midpoint_move(StressByTerm* stress);
  void compute_forces(double spring_dt, bool want_stress, bool noise = true, PassPrologue* prologue = nullptr);
  void check(const PairForceResult& r) const;
  void check_velocities(bool finite) const;
  void add_pair_stress(const PairForceResult& r, StressByTerm& s) const;

  Scene scene_;
  Physics phys_;
  Box box_;
  Particles p_;
  PairList list_;
  PairListBuilder builder_;  // with the pair noise's keys only if the scene has that noise
  PairForces forces_;
  std::optional<BoundaryNoise> boundary_noise_;  // validation.boundary_noise only
  VerletIntegrator integrator_;
  std::optional<DissipativeIntegrator> dissipative_;  // set for "implicit" and "overdamped"
  std::optional<PairDissipation> pair_dissipation_;   // set for integrator.pair_dissipation = "exact"
  std::map<std::int32_t, std::array<double, 3>> external_;
  PairForceResult last_;
  std::uint64_t step_ = 0, step0_ = 0;  // time = time0_ + (step_ - step0_) dt
  double time_ = 0.0, time0_ = 0.0, strain0_ = 0.0;
  double r_list_ = 0.0;
  bool first_ = true;
};

}  // namespace thicken
