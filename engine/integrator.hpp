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

namespace thicken {

class VerletIntegrator {
 public:
  VerletIntegrator(const Physics& phys, std::uint64_t seed);

  // One step runs in three calls, so that a caller can run the middle one inside its own parallel
  // region (the fused step, fused_step.hpp): prepare() before the region for up to max_threads
  // threads; advance_chunks() on each thread t for its chunks [ch_begin, ch_end) (together they
  // must cover every chunk of kChunkRows particles); finish() after the region.
  //
  // advance_chunks closes the previous step (second B with the forces now in p.f, p.t), optionally
  // tallies the kinetic stress sum_i m v' (x) v' of the full-step velocities per chunk, then opens
  // the next step with B A O A. `first` skips the closing kick (there is no previous step). Wraps
  // the new positions with `box` (already at the new time's LE offset).
  void prepare(std::int64_t n, bool kinetic, int max_threads);
  void advance_chunks(int t, Particles& p, const Box& box, std::uint64_t step, bool first, bool kinetic,
                      std::int64_t ch_begin, std::int64_t ch_end);
  // Adds the kinetic sum (in chunk order) to *kinetic if given; returns the largest non-affine
  // displacement since the list build.
  double finish(Stress* kinetic);

  struct ChunkResult {
    double max_d2 = 0.0;  // largest squared non-affine displacement
    bool finite = true;
  };
  // The threads' results so far, combined in thread order (threads that did not run add nothing).
  ChunkResult combined() const;

  // Whether every velocity and spin was finite after the last advance.
  bool finite() const { return finite_; }

  // The closing half kick alone (velocities and spins by dt/2 of the forces in p.f, p.t): before a
  // change of dt, and before the exact dissipation sub-step, which sits between the two kicks.
  void close_step(Particles& p) const;

  // Kinetic stress sum of the current velocities (without advancing), for the initial state.
  static void kinetic_sum(const Particles& p, double rate, double mass, Stress& out);

 private:
  Physics ph_;
  ThermalNoise noise_;
  double c_, sigma_, c_rot_, sigma_rot_;
  std::vector<Stress> partial_;
  std::vector<ChunkResult> thread_results_;  // per thread of the last step
  bool finite_ = true;
};

}  // namespace thicken
