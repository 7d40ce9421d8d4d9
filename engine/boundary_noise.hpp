#pragma once
// validation.boundary_noise (docs/validation.md): LAMMPS' pair brownian with `newton off` evaluates a
// pair across a periodic face twice, once from each sphere, each time with fresh random numbers, so
// the two spheres get independent noise instead of equal and opposite. After the force pass this
// gives j its own draw for every such pair: j's share of the pass's noise is taken back and an
// independent one of the same amplitude put in its place. Not model.md's physics: for validation.
#include <cstdint>

#include "engine/lees_edwards.hpp"
#include "engine/pair_list.hpp"
#include "engine/particles.hpp"
#include "engine/physics.hpp"
#include "engine/thermal_noise.hpp"

namespace thicken {

class BoundaryNoise {
 public:
  BoundaryNoise(const Physics& phys, std::uint64_t seed)
      : phys_(phys),
        pass_(seed, NoiseConsumer::pair, phys.gaussian_noise),
        mirror_(seed, NoiseConsumer::pair_mirror, phys.gaussian_noise) {}

  // Adds to p.f, p.t what turns the pass's step-`step` noise on j into an independent draw, for
  // every listed lubricated pair whose minimum image crosses a face of the box. Returns how many.
  std::int64_t apply(Particles& p, const Box& box, const PairList& list, std::uint64_t step) const;

 private:
  Physics phys_;
  ThermalNoise pass_, mirror_;
};

}  // namespace thicken
