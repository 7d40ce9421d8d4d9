#pragma once
// The pairwise Brownian force of one lubricated pair (model.md §1.5), from its seven unit-variance
// numbers: shared by the force pass and by the validation's boundary-pair noise (boundary_noise.hpp),
// which must rebuild the pass's numbers exactly.
#include <cmath>

namespace thicken {

struct PairNoise {
  double bx, by, bz;     // force on i (j gets -b)
  double nbx, nby, nbz;  // torque of the tangential force, on i and on j alike
  double qx, qy, qz;     // pump torque, +q on i and -q on j
};

// Amplitude sqrt(2 kT A / dt) per mode, FDT mode by mode: noise_scale = sqrt(2 kT / dt), sgn the
// same with the sign the pair's tag order gives, a_sq and Lg the squeeze and log coefficients of
// the pair's gap. The tangential and pump vectors are three numbers each projected onto the plane
// normal to n.
inline __attribute__((always_inline)) PairNoise pair_noise(const double* g, double sgn, double noise_scale, double a_sq,
                                                           double Lg, double sqrt_c_shear, double sqrt_c_pump, double nx,
                                                           double ny, double nz, double a) {
  PairNoise k;
  const double sqrt_l = std::sqrt(Lg);
  const double bn = noise_scale * std::sqrt(a_sq) * g[0];
  const double bt = sgn * sqrt_c_shear * sqrt_l;
  const double gn = g[1] * nx + g[2] * ny + g[3] * nz;
  const double btx = bt * (g[1] - gn * nx), bty = bt * (g[2] - gn * ny), btz = bt * (g[3] - gn * nz);
  k.bx = bn * nx + btx, k.by = bn * ny + bty, k.bz = bn * nz + btz;
  k.nbx = a * (ny * btz - nz * bty), k.nby = a * (nz * btx - nx * btz), k.nbz = a * (nx * bty - ny * btx);
  const double bp = sgn * sqrt_c_pump * sqrt_l;
  const double gp = g[4] * nx + g[5] * ny + g[6] * nz;
  k.qx = bp * (g[4] - gp * nx), k.qy = bp * (g[5] - gp * ny), k.qz = bp * (g[6] - gp * nz);
  return k;
}

}  // namespace thicken
