#pragma once
// The exact sub-step D of the normal pair dissipation (integrator.pair_dissipation = "exact",
// docs/numerics.md "Exact pair dissipation"): each pair's normal relative velocity, under the squeeze
// resistance and the contact dashpot and their noise, is an Ornstein-Uhlenbeck process at fixed
// positions, solved exactly pair after pair (Shardlow's splitting for DPD), the impulse split
// between the two along n. Stable for any dashpot, FDT at any dt, momentum conserved.
#include <cmath>
#include <cstdint>
#include <vector>

#include "engine/lees_edwards.hpp"
#include "engine/pair_colouring.hpp"
#include "engine/pair_list.hpp"
#include "engine/particles.hpp"
#include "engine/physics.hpp"
#include "engine/stress.hpp"
#include "engine/thermal_noise.hpp"

namespace thicken {

// The impulse to j along n (i gets the opposite) of one exact OU step of the normal mode: its
// damping part mu vn (e^{-gamma dt} - 1) and its noise part mu sqrt(kT/mu (1 - e^{-2 gamma dt})) xi,
// for gamma dt = C dt / mu, reduced mass mu and a unit-variance number xi.
struct NormalImpulse {
  double damping, noise;
};

inline NormalImpulse normal_ou_impulse(double gamma_dt, double vn, double mu, double kT, double xi) {
  const double damping = mu * vn * std::expm1(-gamma_dt);  // expm1: exact for small gamma dt too
  const double noise = kT > 0 ? mu * std::sqrt(kT / mu * -std::expm1(-2 * gamma_dt)) * xi : 0.0;
  return {damping, noise};
}

class PairDissipation {
 public:
  PairDissipation(const Physics& phys, std::uint64_t seed);

  // One sub-step of length dt at the current positions (box at their time, list valid for them):
  // updates the velocities in p. With virial, adds per term the virial of the sub-step's mean pair
  // forces -J n / dt (not divided by the volume): damping to lubrication and contact in the ratio
  // of their resistances, noise to brownian.
  void apply(Particles& p, const Box& box, const PairList& list, std::uint64_t step, StressByTerm* virial);

  // Colours are kept from one list build to the next; after a list is replaced (a restore) they
  // are recomputed.
  void forget_colours() { coloured_builds_ = -1; }
  const PairColouring& colouring() const { return colours_; }

 private:
  static constexpr std::int32_t kBlock = 256;  // pairs per block: the virial's partial sums

  Physics ph_;
  ThermalNoise noise_;
  PairColouring colours_;
  std::int64_t coloured_builds_ = -1;
  std::size_t coloured_pairs_ = 0;
  std::vector<std::int32_t> block_start_;  // first block of each colour, then the total
  std::vector<StressByTerm> partial_;      // per block, summed in block order
};

}  // namespace thicken
