#pragma once
// Regularised pairwise lubrication (model.md §1.1): its resistances at a pair's gap, the forces and
// torques they give, and their Jacobian (the resistance matrix's blocks). The one place of these
// formulas: the force pass, the resistance matrix, the pair noise's amplitudes (through the
// resistances) and the validation's boundary noise all call it, so they agree bit for bit.
#include <algorithm>

#include "engine/fast_log.hpp"
#include "engine/physics.hpp"
#include "engine/vec3.hpp"

namespace thicken {

// The scaled gap at which the lubrication resistances are evaluated: model.md's max(xi, 0) + delta
// (shift = delta), or LAMMPS' clamp max(xi, delta) (shift = 0, validation.gap_clamp). One expression
// for both, bit for bit max(xi, 0) + delta when shift = delta.
inline double lubrication_xi(double xi, double shift, double delta) { return std::max(xi + shift, delta); }

// A pair's resistances, 6 pi eta0 included: squeeze c_sq X (+ LAMMPS' log term), shear c_sh L,
// pump c_p L, and L = log(1 / (xi' + delta)) itself (the pair noise's amplitudes take its root).
struct LubricationResistance {
  double squeeze, shear, pump, log;
};

// The lubrication forces of one pair: on i (j gets -f), and the torques on i and on j.
struct LubricationForce {
  Vec3 f, ti, tj;
};

class LubricationLaw {
 public:
  explicit LubricationLaw(const Physics& ph)
      : a_(ph.radius),
        inv_a_(1.0 / ph.radius),
        cut2_(ph.cutoff * ph.cutoff),
        gap_shift_(ph.lub_gap_shift()),
        delta_(ph.lub_delta),
        c_squeeze_(ph.c_squeeze),
        c_squeeze_log_(ph.squeeze_log ? ph.c_squeeze * 0.9 : 0.0),  // LAMMPS' (9/40) a L = 0.9 (a/4) L
        c_shear_(ph.c_shear),
        c_pump_(ph.c_pump),
        contact_point_flow_(ph.contact_point_flow_rate()),
        spin_shift_a_(ph.radius * ph.lammps_spin_shift) {}

  // Whether a pair at squared distance r2 is lubricated (r < cutoff).
  inline __attribute__((always_inline)) bool acts(double r2) const { return r2 < cut2_; }

  // The resistances at squared distance r2 and overlap d - r. Listed pairs beyond the cutoff (the
  // skin) get exactly zero: every coefficient times 0, without a branch, so that the pair loop
  // vectorises.
  inline __attribute__((always_inline)) LubricationResistance resistance(double r2, double overlap) const {
    const double xi = lubrication_xi(-overlap * inv_a_, gap_shift_, delta_);
    const double live = acts(r2) ? 1.0 : 0.0;
    const double X = live / xi;
    // log(1/xi) for xi < 1, else 0 (log of 1 is exactly 0): no branch
    const double L = live * (0.0 - log_branch_free(std::min(xi, 1.0)));
    return {c_squeeze_ * X + c_squeeze_log_ * L, c_shear_ * L, c_pump_ * L, L};
  }

  // The squeeze and shear force on i for the normal relative velocity vn and the tangential
  // relative surface velocity ut (model.md §1).
  static inline __attribute__((always_inline)) Vec3 force_on_i(const LubricationResistance& c, double vn, Vec3 ut,
                                                               Vec3 n) {
    return (c.squeeze * vn) * n + c.shear * ut;
  }

  // Forces and torques of the pair at overlap d - r, with vn and ut as in force_on_i and the spin
  // difference w_i - w_j (the pump's torque -c_p (I - nn)(w_i - w_j) on i, the opposite on j).
  inline __attribute__((always_inline)) LubricationForce force(const LubricationResistance& c, double overlap,
                                                               double vn, Vec3 ut, Vec3 n, Vec3 spin_difference) const {
    // Validation only, else 0 (docs/validation.md). LAMMPS' rotation reference: the pair modes
    // see the spin sum less rate (Lz - 1) in y, so the tangential velocity gains
    // a (rate (Lz - 1) y) x n. LAMMPS' contact-point flow: du gains overlap rate n_z x.
    const double fl = contact_point_flow_ * overlap * n.z;
    const double seen_vn = vn + fl * n.x;
    const Vec3 seen_ut = {(ut.x + fl * (1.0 - n.x * n.x)) + spin_shift_a_ * n.z, ut.y - fl * (n.x * n.y),
                          (ut.z - fl * (n.x * n.z)) - spin_shift_a_ * n.x};
    const Vec3 shear = c.shear * seen_ut;
    const Vec3 t = surface_torque(a_, n, shear);
    const Vec3 pump = c.pump * tangential(spin_difference, n);
    return {force_on_i(c, seen_vn, seen_ut, n), t - pump, t + pump};
  }

  // The four 3x3 blocks of the pair's resistance seen from one member: rows (v, w) of that member,
  // columns (v, w) of itself (self = true) or of the other member. sign = +1 for the first member
  // (n points from it to the other), -1 for the second. With A = a_sq nn + a_sh (I - nn),
  // B = a a_sh [n]x, W = a^2 a_sh (I - nn), Q = a_pu (I - nn):
  //   self:  [[A, -sB], [sB, W + Q]]      other: [[-A, -sB], [-sB, W - Q]]
  // force() (F_i = A dv + a a_sh [n]x (w_i + w_j), T_i = a [n]x F_shear - a_pu (I - nn)(w_i - w_j))
  // differentiated with respect to the velocities and negated; the validation's shifts are constant
  // and drop out.
  void blocks(const LubricationResistance& c, Vec3 nv, double sign, bool self, double out[6][6]) const {
    const double n[3] = {nv.x, nv.y, nv.z};
    const double cross[3][3] = {{0, -n[2], n[1]}, {n[2], 0, -n[0]}, {-n[1], n[0], 0}};
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 3; ++k) {
        const double nn = n[r] * n[k];
        const double proj = (r == k ? 1.0 : 0.0) - nn;
        const double A = c.squeeze * nn + c.shear * proj;
        const double B = sign * a_ * c.shear * cross[r][k];
        const double W = a_ * a_ * c.shear * proj, Q = c.pump * proj;
        if (self) {
          out[r][k] = A, out[r][3 + k] = -B, out[3 + r][k] = B, out[3 + r][3 + k] = W + Q;
        } else {
          out[r][k] = -A, out[r][3 + k] = -B, out[3 + r][k] = -B, out[3 + r][3 + k] = W - Q;
        }
      }
  }

 private:
  double a_, inv_a_, cut2_, gap_shift_, delta_;
  double c_squeeze_, c_squeeze_log_, c_shear_, c_pump_;
  double contact_point_flow_, spin_shift_a_;  // validation.contact_point_flow, lammps_rotation; else 0
};

}  // namespace thicken
