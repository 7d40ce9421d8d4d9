#pragma once
// The electrostatic double-layer repulsion of Mari, Seto, Morris and Denn (J. Rheol. 2014) and Singh
// et al. (J. Rheol. 2018), as LF-DEM writes it (model.md §1.6): a normal force F_R exp(-h / lambda)
// at gap h >= 0 and F_R inside contact (h < 0), cut at h = kRepulsionReach lambda. Conservative and
// central: no torque, no noise, no dissipation. The force pass is its one caller.
#include <algorithm>
#include <cmath>

#include "engine/physics.hpp"

namespace thicken {

class RepulsionLaw {
 public:
  explicit RepulsionLaw(const Physics& ph) : force_(ph.rep_force), inv_length_(1.0 / ph.rep_length), gap_(ph.rep_gap) {}

  // Positive inside the range (h < rep_gap), for the pass's pick of the pairs it acts on (the same
  // sign test as the contacts' overlap): rep_gap - h with h = -overlap.
  inline __attribute__((always_inline)) double reach(double overlap) const { return gap_ + overlap; }

  // The force on i along n (n points from i to j, so a repulsion is negative): -F_R exp(-h / lambda)
  // at h >= 0, exactly -F_R in contact (exp(0) = 1).
  inline __attribute__((always_inline)) double along_n(double overlap) const {
    const double h = std::max(-overlap, 0.0);
    return -(force_ * std::exp(-h * inv_length_));
  }

 private:
  double force_, inv_length_, gap_;
};

}  // namespace thicken
