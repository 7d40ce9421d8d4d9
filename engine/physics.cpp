#include "engine/physics.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "engine/errors.hpp"

namespace thicken {

Physics make_physics(const Scene& s) {
  Physics p;
  const auto& in = s.integrator;
  if (in.type == "verlet")
    p.scheme = Scheme::verlet;
  else if (in.type == "implicit")
    p.scheme = Scheme::implicit;
  else if (in.type == "overdamped")
    p.scheme = Scheme::overdamped;
  else
    throw InputError(fmt::format("{}: integrator.type: unknown '{}'; use \"verlet\", \"implicit\" or \"overdamped\"",
                                 s.source, in.type));
  p.theta = in.theta;
  p.tolerance = in.tolerance;
  p.max_iterations = in.max_iterations;
  p.direct_solver = in.solver == "ldlt";
  const double a = p.radius;
  p.rate = s.flow.rate;
  if (s.flow.stress > 0) {
    // Stress control starts from the rate a Maron-Pierce viscosity (1 - phi/0.64)^-2 gives the
    // imposed stress: within a factor of a few of the flow curve, which the controller then finds.
    if (!(s.drag.eta0 > 0))
      throw InputError(fmt::format("{}: flow.stress: stress control needs a solvent (drag.eta0 > 0)", s.source));
    const double gap = std::max(1.0 - s.system.phi / 0.64, 0.05);
    p.stress_target = s.flow.stress;
    p.stress_tau = s.flow.stress_tau;
    p.rate = s.flow.stress * gap * gap / s.drag.eta0;
  }

  p.contact = s.contact.enabled;
  p.kn = s.contact.k > 0 ? s.contact.k : s.contact.k0 * s.flow.rate;
  if (p.contact && p.kn <= 0)
    throw InputError(
        fmt::format("{}: contact.k0: the contact stiffness k = k0 * rate is {}; set contact.k > 0 "
                    "when flow.rate = 0",
                    s.source, p.kn));
  p.kt = s.contact.kt_ratio * p.kn;
  p.mu = s.contact.mu;
  // The dashpot's damping ratio is that of the pair's own spring (reduced mass m/2), so a collision's
  // restitution does not depend on k: a hard-contact limit exists (docs/science.md, "The contact dashpot").
  p.c_dash = p.contact ? 2 * s.contact.damping_ratio * std::sqrt(p.kn * p.mass / 2) : 0.0;
  if (p.c_dash > 0 && p.scheme != Scheme::verlet)
    throw InputError(
        fmt::format("{}: contact.damping_ratio: the contact dashpot is integrated with "
                    "integrator.type = \"verlet\" only",
                    s.source));
  p.friction = p.contact && p.mu > 0 && p.kt > 0;

  p.eta0 = s.drag.eta0;
  p.zeta = 6 * M_PI * p.eta0 * a;
  p.zeta_r = 8 * M_PI * p.eta0 * a * a * a;
  p.rotation_towards_flow = s.drag.rotation == "flow";
  p.drag_spin_y = p.rotation_towards_flow ? 0.5 * p.rate : 0.0;
  // LAMMPS' pair_lubricate takes 0.5 h_rate[4] = 0.5 rate Lz as the flow's spin, both for the
  // one-body torque and, through shifted spins, in the pair modes (docs/validation.md).
  // The pair-level artefacts are emulated in the explicit force pass only.
  for (const auto& [on, key] : {std::pair{s.validation.lammps_rotation, "validation.lammps_rotation"},
                                std::pair{s.validation.boundary_noise, "validation.boundary_noise"},
                                std::pair{s.validation.gap_clamp, "validation.gap_clamp"},
                                std::pair{s.validation.contact_point_flow, "validation.contact_point_flow"}})
    if (on && p.scheme != Scheme::verlet)
      throw InputError(fmt::format("{}: {}: emulated with integrator.type = \"verlet\" only", s.source, key));
  if (s.validation.lammps_rotation) {
    p.drag_spin_y = 0.5 * p.rate * s.system.L;
    p.lammps_spin_shift = p.rate * (s.system.L - 1.0);
  }
  p.boundary_noise = s.validation.boundary_noise;
  p.one_body_stresslet = s.validation.one_body_stresslet;
  p.unsymmetrised_xz = s.validation.unsymmetrised_xz;

  p.lubrication = s.lubrication.enabled && p.eta0 > 0;
  p.log_terms = s.lubrication.log_terms;
  p.squeeze_log = s.lubrication.squeeze_log;
  p.lub_delta = s.lubrication.delta;
  p.gap_clamp = s.validation.gap_clamp;
  // LAMMPS' pair modes subtract the flow at the contact points, 2a apart, where model.md's relative
  // surface velocity carries the flow between the centres, r apart: the difference is overlap Gamma.n.
  p.contact_point_flow = s.validation.contact_point_flow;
  p.cap_with_dashpot = s.validation.friction_cap_with_dashpot;
  p.lub_max_gap = s.lubrication.max_gap;
  p.c_squeeze = 6 * M_PI * p.eta0 * a / 4;
  p.c_shear = p.log_terms ? 6 * M_PI * p.eta0 * a / 6 : 0.0;
  const double pump = s.lubrication.pump == "jo" ? 0.1 : s.lubrication.pump == "lammps" ? 1.0 / 40 : 0.0;
  p.c_pump = p.log_terms ? 6 * M_PI * p.eta0 * a * a * a * pump : 0.0;

  p.repulsion = s.repulsion.force > 0;
  if (p.repulsion) {
    p.rep_force = s.repulsion.force;
    p.rep_length = s.repulsion.length;
    p.rep_gap = kRepulsionReach * p.rep_length;
  }

  p.kT = s.thermal.kT;
  p.thermal = p.kT > 0;
  p.lubrication_noise = p.thermal && p.lubrication && s.thermal.lubrication_noise;
  p.gaussian_noise = s.thermal.noise == "gaussian";

  if (p.scheme == Scheme::overdamped && !(p.eta0 > 0))
    throw InputError(
        fmt::format("{}: drag.eta0: overdamped integration needs a solvent (eta0 > 0) so that the "
                    "resistance matrix is positive definite",
                    s.source));
  p.exact_pair_dissipation = in.pair_dissipation == "exact";
  if (p.exact_pair_dissipation && p.scheme != Scheme::verlet)
    throw InputError(fmt::format(
        "{}: integrator.pair_dissipation: \"exact\" is a sub-step of integrator.type = \"verlet\"", s.source));
  // The emulations that change the normal mode's force or noise are written in the force pass only.
  for (const auto& [on, key] :
       {std::pair{s.validation.boundary_noise, "validation.boundary_noise"},
        std::pair{s.validation.contact_point_flow, "validation.contact_point_flow"},
        std::pair{s.validation.friction_cap_with_dashpot, "validation.friction_cap_with_dashpot"}})
    if (on && p.exact_pair_dissipation)
      throw InputError(
          fmt::format("{}: {}: emulated with integrator.pair_dissipation = \"explicit\" only", s.source, key));
  p.skin = s.integrator.skin;
  p.cutoff = p.lubrication ? 2 * a + p.lub_max_gap * a : 2 * a;
  // The repulsion lives inside the lubrication's range, which sets the pair list; without
  // lubrication its own range does (io/scene_resolve.cpp refuses a longer one with its location).
  if (p.repulsion) {
    if (p.lubrication && 2 * a + p.rep_gap > p.cutoff)
      throw InputError(
          fmt::format("{}: repulsion.length: its range {} lengths = {} d exceeds the lubrication range "
                      "max_gap a = {} d, which sets the pair list",
                      s.source, kRepulsionReach, p.rep_gap, p.lub_max_gap * a));
    p.cutoff = std::max(p.cutoff, 2 * a + p.rep_gap);
  }
  const auto& in_dt = s.integrator;
  p.dt = in_dt.dt > 0 ? in_dt.dt : in_dt.dt_chosen > 0 ? in_dt.dt_chosen : auto_time_step(p, in_dt.safety);
  if (!(p.dt > 0) || !std::isfinite(p.dt))
    throw InputError(fmt::format("{}: integrator.dt: no stiff term sets a time scale; give integrator.dt", s.source));
  return p;
}

namespace {
constexpr double kNearContacts = 10.0;  // model.md §5: sum of C over 6-10 near-contacts
constexpr double kContacts = 6.0;       // touching neighbours of one sphere, each with its dashpot

// Explicit stability of the dissipation the force pass integrates, whatever the safety: a particle
// can sit at contact with several neighbours at once, and needs dt < 2 mu / sum C; half of that bound
// is kept as margin. In the pass: ~10 squeeze dashpots and ~6 contact dashpots on the pair's mass
// m/2; with exact pair dissipation those are exact (D) and the shear modes stay, ~10 of them at their
// contact value c_shear log(1/delta) on a sticking pair's mass m/7. Infinite without either.
double dissipation_cap(const Physics& p) {
  const double none = std::numeric_limits<double>::infinity();
  if (p.scheme == Scheme::verlet && p.exact_pair_dissipation) {
    const double mu_t = 1.0 / (2 / p.mass + 2 * p.radius * p.radius / p.inertia), L0 = std::log(1.0 / p.lub_delta);
    return p.lubrication && p.c_shear > 0 && L0 > 0 ? 0.5 * 2 * mu_t / (kNearContacts * p.c_shear * L0) : none;
  }
  const double mu_m = p.mass / 2;
  double c = p.c_dash > 0 ? kContacts * p.c_dash : 0.0;
  if (p.lubrication && p.scheme == Scheme::verlet) c += kNearContacts * p.c_squeeze / p.lub_delta;
  return c > 0 ? 0.5 * 2 * mu_m / c : none;
}
}  // namespace

double auto_time_step(const Physics& p, double safety) {
  const double mu_m = p.mass / 2;
  double t = std::numeric_limits<double>::infinity();
  if (p.scheme == Scheme::overdamped) {
    // Without inertia a contact spring relaxes at k times the mobility of its mode: forward Euler in
    // the springs is stable below 2 / (that rate), divided by the number of simultaneous contacts.
    const double a = p.radius;
    if (p.contact && p.kn > 0) t = std::min(t, 1.0 / (2 / p.zeta * p.kn));
    if (p.friction) t = std::min(t, 1.0 / ((2 / p.zeta + 2 * a * a / p.zeta_r) * p.kt));
    if (p.repulsion) t = std::min(t, 1.0 / (2 / p.zeta * p.rep_force / p.rep_length));
    return safety * M_PI * t;
  }
  if (p.contact && p.kn > 0) t = std::min(t, M_PI * std::sqrt(mu_m / p.kn));
  // The sticking tangential mode moves both spheres and spins them: its effective mass is
  // 1 / (2/m + 2 a^2 / I) = m/7, so its period is 0.53 of the normal one.
  if (p.friction) t = std::min(t, M_PI * std::sqrt(1.0 / (2 / p.mass + 2 * p.radius * p.radius / p.inertia) / p.kt));
  // The repulsion's stiffness at contact, F_R / lambda, as a spring: soft next to the contacts
  // unless they are off.
  if (p.repulsion) t = std::min(t, M_PI * std::sqrt(mu_m * p.rep_length / p.rep_force));
  // Drag is integrated exactly (OU step), so it sets no bound; without contacts use the drag time.
  if (!std::isfinite(t) && p.zeta > 0) t = p.mass / p.zeta;
  return std::min(safety * t, dissipation_cap(p));
}

double stable_time_step(const Physics& p) {
  // Each contact's stiffness, mass-weighted, is at most k/mu_m + k_t/mu_t on its two spheres; summed
  // over the contacts of a sphere that touches kContacts others this bounds the network's fastest
  // mode (Gershgorin), and leapfrog is stable for omega dt < 2.
  double w2 = 0;
  if (p.contact && p.kn > 0) w2 += p.kn / (p.mass / 2);
  if (p.friction) w2 += p.kt * (2 / p.mass + 2 * p.radius * p.radius / p.inertia);
  const double springs = w2 > 0 ? 2 / std::sqrt(kContacts * w2) : std::numeric_limits<double>::infinity();
  return std::min(springs, dissipation_cap(p));
}

Physics pass_physics(const Physics& p) {
  Physics out = p;
  if (p.exact_pair_dissipation) out.c_dash = 0.0;  // every contact is D's (the squeeze: exact_pairs.hpp)
  return out;
}

}  // namespace thicken
