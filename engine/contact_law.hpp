#pragma once
// The normal contact force of two overlapping spheres (model.md §1.2): a Hookean spring k overlap
// along n and, with contact.damping_ratio, a dashpot c_dash on the normal relative velocity
// (docs/science.md, "The contact dashpot"). The dashpot's noise rides on the squeeze mode's pair
// noise (pair_noise.hpp), so FDT holds for it too.
#include "engine/physics.hpp"

namespace thicken {

// The normal force of one contact: the spring's magnitude k overlap (the part friction's Coulomb
// cap and the contact lists see) and the whole force on i along n, dashpot included.
struct ContactNormal {
  double spring, along_n;
};

class ContactLaw {
 public:
  explicit ContactLaw(const Physics& ph) : kn_(ph.kn), c_dash_(ph.c_dash) {}

  inline __attribute__((always_inline)) double spring(double overlap) const { return kn_ * overlap; }

  // At overlap > 0 and normal relative velocity vn: along_n = c_dash vn - k overlap, exactly
  // -k overlap without a dashpot.
  inline __attribute__((always_inline)) ContactNormal normal(double overlap, double vn) const {
    const double s = spring(overlap);
    return {s, c_dash_ * vn - s};
  }

  // The dashpot's resistance: c_dash in contact, else 0. Branch-free, so that the pair loop stays
  // vectorised (the pair noise's normal amplitude).
  inline __attribute__((always_inline)) double dashpot(double overlap) const { return overlap > 0 ? c_dash_ : 0.0; }

 private:
  double kn_, c_dash_;
};

}  // namespace thicken
