#pragma once
// Which pairs the exact dissipation sub-step D takes (integrator.pair_dissipation = "exact",
// docs/numerics.md): those in contact (the dashpot is stiff) and those whose squeeze mode relaxes by
// more than kExactGammaDt per step; the force pass keeps the squeeze of the others, each so slow that
// a particle's ~10 of them stay far inside the explicit bound. Decided from the pair's own
// resistance at the positions, which the pass and D compute alike: never from the threads.
#include <limits>

#include "engine/physics.hpp"

namespace thicken {

inline constexpr double kExactGammaDt = 0.01;

class ExactPairRule {
 public:
  explicit ExactPairRule(const Physics& ph)
      : overlap_above_(ph.exact_pair_dissipation ? 0.0 : kNone),
        squeeze_above_(ph.exact_pair_dissipation ? kExactGammaDt * (ph.mass / 2) / ph.dt : kNone) {}

  // With explicit pair dissipation never (both limits infinite).
  inline __attribute__((always_inline)) bool takes(double squeeze, double overlap) const {
    return overlap > overlap_above_ || squeeze > squeeze_above_;
  }

 private:
  static constexpr double kNone = std::numeric_limits<double>::infinity();
  double overlap_above_, squeeze_above_;
};

}  // namespace thicken
