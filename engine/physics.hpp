#pragma once
// The model's constants derived once from a scene (model.md §1, §5), in reduced units m = d = kT = 1
// unless the scene says otherwise. The pair laws (engine/*_law.hpp) take their constants from it.
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "engine/params.hpp"

namespace thicken {

inline constexpr const char* kEtaRDefinition = "sigma_xz / (eta0 rate); the solvent's 1 is not included";

// The repulsion acts out to this many screening lengths, LF-DEM's default (exp(-7) = 9e-4 of F_R
// is left out there): far enough that the cut is below the noise, short enough to fit the pair list.
inline constexpr double kRepulsionReach = 7.0;

enum class Scheme { verlet, implicit, overdamped };

struct Physics {
  // particle
  double mass = 1.0, radius = 0.5, inertia = 0.1;  // I = (2/5) m a^2
  // flow; under stress control (stress_target > 0) rate is the controller's current rate
  double rate = 0.0;
  double stress_target = 0.0, stress_tau = 0.0;
  // contact (§1.2, §1.3)
  bool contact = true, friction = true;
  double kn = 0.0, kt = 0.0, mu = 0.0;
  double c_dash = 0.0;  // normal dashpot inside contact: 2 damping_ratio sqrt(kn m/2) (0 = none)
  // lubrication (§1.1), coefficients already multiplied by 6 pi eta0
  bool lubrication = true, log_terms = true, squeeze_log = false;
  double lub_delta = 1e-3, lub_max_gap = 0.5;
  double c_squeeze = 0.0;  // 6 pi eta0 a/4   (times X = 1/(xi + delta))
  double c_shear = 0.0;    // 6 pi eta0 a/6   (times L = log(1/(xi + delta)))
  double c_pump = 0.0;     // 6 pi eta0 c_p/L (JO: a^3/10, LAMMPS: a^3/40)
  // repulsion (§1.6): rep_force exp(-max(h, 0) / rep_length) for h < rep_gap (kRepulsionReach lengths)
  bool repulsion = false;
  double rep_force = 0.0, rep_length = 1.0, rep_gap = 0.0;
  // drag (§1.4)
  double eta0 = 1.0, zeta = 0.0, zeta_r = 0.0;
  bool rotation_towards_flow = true;
  double drag_spin_y = 0.0;  // the spin the rotational drag relaxes towards: rate/2, 0, or LAMMPS' rate Lz/2
  // thermal (§1.5)
  double kT = 0.0;
  bool thermal = false, lubrication_noise = false;
  bool gaussian_noise = false;  // Gaussian or variance-matched uniform random numbers
  // LAMMPS peer artefacts, for validation only (ValidationParams, docs/validation.md)
  double lammps_spin_shift = 0.0;  // rate (Lz - 1): taken off the pair's spin sum (y) in the lubrication modes
  bool boundary_noise = false, one_body_stresslet = false, unsymmetrised_xz = false;
  bool gap_clamp = false;           // LAMMPS' clamp of the lubrication gap (lubrication_law.hpp)
  bool contact_point_flow = false;  // LAMMPS' contact-point flow: the pair modes see du + overlap rate n_z x
  bool cap_with_dashpot = false;    // LAMMPS' Coulomb cap on the whole normal force, dashpot included
  // integration
  Scheme scheme = Scheme::verlet;
  double dt = 0.0;
  bool exact_pair_dissipation = false;   // the normal dashpots in D, not in the force pass (pair_dissipation.hpp)
  double theta = 1.0, tolerance = 1e-8;  // implicit / overdamped solves (engine/dissipative_integrator.hpp)
  int max_iterations = 5000;
  bool direct_solver = false;
  // ranges: a pair interacts when r < cutoff; the list keeps pairs with r < cutoff + skin
  double cutoff = 1.0, skin = 0.05;

  double omega_flow_y() const { return drag_spin_y; }
  // The shift of lubrication_xi: delta (model.md), or 0 with LAMMPS' clamp.
  double lub_gap_shift() const { return gap_clamp ? 0.0 : lub_delta; }
  // The factor of overlap n_z x in the pair modes' du: the rate with LAMMPS' contact-point flow, else 0.
  double contact_point_flow_rate() const { return contact_point_flow ? rate : 0.0; }
  bool stress_controlled() const { return stress_target > 0; }
  // Strain per step; without shear, and under stress control (the rate changes), strain-valued
  // scene keys are read as times.
  double strain_per_step() const { return rate > 0 && !stress_controlled() ? rate * dt : dt; }
  // The most steps a strain may span: the step counter is 64 bits and the clock step * dt a double,
  // which counts whole steps exactly up to 2^53.
  static constexpr double kMaxSteps = 9007199254740992.0;
  // The steps that cover a strain (a time without shear): the last one may end just past it.
  std::uint64_t steps_of(double strain) const {
    return static_cast<std::uint64_t>(std::ceil(strain / strain_per_step() - 1e-9));
  }
  // The steps between two events `interval` apart (output.sample_every, ...): the nearest whole
  // number, at least one.
  std::uint64_t steps_between(double interval) const {
    return std::max<std::uint64_t>(1, std::llround(interval / strain_per_step()));
  }
  // eta_r = sigma_xz / (eta0 rate), without the solvent's 1; NaN without shear or solvent.
  double eta_r(double sigma_xz) const { return rate > 0 && eta0 > 0 ? sigma_xz / (eta0 * rate) : NAN; }
};

// Derives the constants; throws InputError for inconsistent combinations.
Physics make_physics(const Scene& scene);

// The constants the force pass sees: with exact pair dissipation without c_dash (every contact's is
// D's), the pass leaving out the squeeze of the pairs D takes too (exact_pairs.hpp) with its noise.
Physics pass_physics(const Physics& p);

// verlet: dt = min(safety * min(pi sqrt(mu_m / k), pi sqrt(mu_t / k_t)), mu_m / (10 C0)): the normal
// contact half-period (mu_m = m/2) and the sticking tangential one (mu_t = m/7 with rotation), scaled
// by the safety factor, capped by half the explicit stability limit of ~10 squeeze dashpots at
// contact (C0 = 6 pi eta0 a / (4 delta) = 2356 eta0) and of ~6 contact dashpots (c_dash).
// implicit, and verlet with exact pair dissipation: the same without the dashpot cap (the latter capped
// instead by the explicit shear lubrication modes, 10 c_shear log(1/delta) on the sticking mass m/7).
// overdamped: safety * pi * min(1 / (b_n k), 1 / (b_t k_t)), the relaxation times of a contact's
// normal and sticking tangential modes under drag alone (mobilities b_n = 2/zeta, b_t = 2/zeta +
// 2 a^2/zeta_r). docs/numerics.md.
double auto_time_step(const Physics& p, double safety);

// The largest Verlet step that is stable, whatever its accuracy: the contact springs' (omega dt < 2
// for the fastest mode of a sphere touching 6 others, omega^2 <= 6 (k/mu_m + k_t/mu_t)) and
// auto_time_step's cap on the explicit dissipation (the dashpots, or with exact pair dissipation the
// shear modes). The ladder of integrator.dt_error stays below it.
double stable_time_step(const Physics& p);

}  // namespace thicken
