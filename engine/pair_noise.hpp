#pragma once
// The pairwise Brownian force of one lubricated pair (model.md §1.5), from its seven unit-variance
// numbers: shared by the force pass and by the validation's boundary-pair noise (boundary_noise.hpp),
// which must rebuild the pass's numbers exactly.
#include <cmath>

#include "engine/lubrication_law.hpp"
#include "engine/physics.hpp"
#include "engine/vec3.hpp"

namespace thicken {

struct PairNoise {
  Vec3 b;   // force on i (j gets -b)
  Vec3 nb;  // torque of the tangential force, on i and on j alike
  Vec3 q;   // pump torque, +q on i and -q on j
};

class PairNoiseLaw {
 public:
  explicit PairNoiseLaw(const Physics& ph)
      : scale_(std::sqrt(2 * ph.kT / ph.dt)),
        sqrt_c_shear_(std::sqrt(ph.c_shear)),
        sqrt_c_pump_(std::sqrt(ph.c_pump)),
        a_(ph.radius) {}

  // The amplitude scale sqrt(2 kT / dt) with the sign the pair's tag order gives (flip: i has the
  // higher tag). The same physical noise whichever particle is i: the normal term flips with n by
  // itself, the tangential and pump vectors (built from g, not n) need the sign.
  inline __attribute__((always_inline)) double signed_scale(bool flip) const { return flip ? -scale_ : scale_; }

  // Amplitude sqrt(2 kT A / dt) per mode, FDT mode by mode, with the resistances c of the pair's gap
  // and, in the squeeze mode, the contact dashpot's (contact_law.hpp). sgn = signed_scale(flip).
  // The tangential and pump vectors are three numbers each projected onto the plane normal to n.
  inline __attribute__((always_inline)) PairNoise force(const double* g, double sgn, const LubricationResistance& c,
                                                        double dashpot, Vec3 n) const {
    const double sqrt_l = std::sqrt(c.log);
    const double bn = scale_ * std::sqrt(c.squeeze + dashpot) * g[0];
    const double bt = sgn * sqrt_c_shear_ * sqrt_l;
    const Vec3 t = bt * tangential({g[1], g[2], g[3]}, n);
    const double bp = sgn * sqrt_c_pump_ * sqrt_l;
    return {bn * n + t, surface_torque(a_, n, t), bp * tangential({g[4], g[5], g[6]}, n)};
  }

 private:
  double scale_, sqrt_c_shear_, sqrt_c_pump_, a_;
};

}  // namespace thicken
