#pragma once
// Cundall-Strack friction (model.md §1.3): a tangential spring per touching pair, stored as the
// stretch s of j's contact point relative to i's, with a Coulomb cap. The pass keeps the springs
// (PairList::hx, hy, hz) and deletes them when the contact opens; this is what a spring does while
// it lives.
#include <cmath>

#include "engine/contact_law.hpp"
#include "engine/physics.hpp"
#include "engine/vec3.hpp"

namespace thicken {

// The tangential force on i (j gets -f) and its torque, the same on both spheres.
struct FrictionForce {
  Vec3 f, torque;
};

class FrictionLaw {
 public:
  explicit FrictionLaw(const Physics& ph)
      : a_(ph.radius), kt_(ph.kt), mu_(ph.mu), cap_with_dashpot_(ph.cap_with_dashpot) {}

  // One step of a contact's spring s: s += ut dt (ut the tangential relative surface velocity),
  // projected onto the tangent plane of n, then capped; returns its force, s updated in place.
  inline __attribute__((always_inline)) FrictionForce advance(Vec3& s, Vec3 ut, double dt, Vec3 n,
                                                              const ContactNormal& normal) const {
    s = tangential(s + dt * ut, n);
    Vec3 f = kt_ * s;
    const double f2 = dot(f, f);
    // Coulomb on the spring force (model.md §1.3), or on |spring + dashpot| as LAMMPS' gran/hooke
    // (validation.friction_cap_with_dashpot): the same bits without a dashpot, |-k overlap| = k overlap.
    const double cap = mu_ * (cap_with_dashpot_ ? std::abs(normal.along_n) : normal.spring);
    if (f2 > cap * cap) {  // slip: the stored spring sits on the Coulomb cone
      const double scale = cap / std::sqrt(f2);
      s = scale * s;
      f = scale * f;
    }
    return {f, surface_torque(a_, n, f)};
  }

  // |F_t| = k_t |s| of a stored spring (the contact lists of the analyses).
  double force_magnitude(Vec3 s) const { return kt_ * std::sqrt(dot(s, s)); }

 private:
  double a_, kt_, mu_;
  bool cap_with_dashpot_;
};

}  // namespace thicken
