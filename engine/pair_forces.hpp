#pragma once
// One pass over the pair list computing every enabled pair term (model.md §1.1-§1.3, §1.5), then a
// fixed-order gather per particle: deterministic for any thread count, no atomics.
#include <cstdint>
#include <vector>

#include "engine/lees_edwards.hpp"
#include "engine/pair_list.hpp"
#include "engine/particles.hpp"
#include "engine/physics.hpp"
#include "engine/stress.hpp"
#include "engine/thermal_noise.hpp"

namespace thicken {

struct PairForceResult {
  StressByTerm virial;          // sum over pairs of sym(dr (x) F_i) per term (not divided by V)
  std::int64_t contacts = 0;    // pairs with r < d
  double max_overlap = 0.0;     // max (d - r) over contacts
  std::int32_t worst_i = -1, worst_j = -1;  // tags of the most overlapping pair
  bool finite = true;           // false if any force came out NaN or Inf
};

class PairForces {
 public:
  PairForces(const Physics& phys, std::uint64_t seed) : phys_(phys), noise_(seed, NoiseConsumer::pair, phys.gaussian_noise) {}

  // Forces and torques of all pair terms into p.f*, p.t*. spring_dt is the time over which the
  // tangential springs are advanced (dt in a step, 0 for the initial evaluation). With want_stress
  // the virial is accumulated per term; otherwise that work is compiled out. noise = false leaves the
  // pairwise Brownian forces out even when the scene has them (the overdamped midpoint corrector).
  PairForceResult compute(Particles& p, const Box& box, PairList& list, std::uint64_t step, double spring_dt,
                          bool want_stress, bool noise = true);

  // Adds to each particle what it received as the second member of its pairs (list.fj*, list.tj*),
  // in ascending pair order: the fixed-order half of the force pass.
  void gather(Particles& p, const PairList& list) const;

 private:
  struct ChunkPartial {
    StressByTerm virial;
    std::int64_t contacts;
    double max_overlap;
    std::int32_t worst_i, worst_j;
    bool finite;
  };
  template <bool Contact, bool Friction, bool Lub, bool LubNoise, bool Stress>
  void pass(Particles& p, const Box& box, PairList& list, std::uint64_t step, double spring_dt);

  Physics phys_;
  ThermalNoise noise_;
  std::vector<ChunkPartial> chunks_;
};

}  // namespace thicken
