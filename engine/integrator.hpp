#pragma once
// Inertial Langevin integration, BAOAB splitting (model.md §2.2): B = half kick with the pair forces,
// A = half drift, O = exact Ornstein-Uhlenbeck step of the Stokes drag and its noise towards the
// imposed flow u = rate z x_hat and Omega = (0, rate/2, 0). Pair forces are evaluated after AOA with
// the new positions and the post-O velocities, as LAMMPS evaluates them with v(t + dt/2).
#include <cstdint>
#include <vector>

#include "engine/lees_edwards.hpp"
#include "engine/particles.hpp"
#include "engine/physics.hpp"
#include "engine/stress.hpp"
#include "engine/thermal_noise.hpp"
#include "engine/work_split.hpp"

namespace thicken {

class VerletIntegrator {
 public:
  VerletIntegrator(const Physics& phys, std::uint64_t seed);

  // Closes the previous step (second B with the forces now in p.f, p.t), optionally tallies the
  // kinetic stress sum_i m v' (x) v' of the full-step velocities, then opens the next step with
  // B A O A. Returns the largest non-affine displacement since the list
  // build. `first` skips the closing kick (there is no previous step).
  // Wraps the new positions with `box` (already at the new time's LE offset).
  double advance(Particles& p, const Box& box, std::uint64_t step, bool first, Stress* kinetic);

  // Whether every velocity and spin was finite after the last advance.
  bool finite() const { return finite_; }

  // Kinetic stress sum of the current velocities (without advancing), for the initial state.
  static void kinetic_sum(const Particles& p, double rate, double mass, Stress& out);

 private:
  Physics ph_;
  ThermalNoise noise_;
  double c_, sigma_, c_rot_, sigma_rot_;
  std::vector<Stress> partial_;
  LoopSplit split_;  // which chunks each thread advances
  bool finite_ = true;
};

}  // namespace thicken
