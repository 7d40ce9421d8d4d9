#pragma once
// The typed, validated scene: every key of conventions.md with its default (docs/scenes.md).
// Plain data; io/scene.cpp fills it from TOML and --set overrides, and writes it back resolved.
#include <cstdint>
#include <string>
#include <vector>

namespace thicken {

struct SystemParams {
  std::int64_t N = 1688;      // number of particles; load_scene derives it from L and phi when only L is given
  double L = 0.0;             // cubic box edge; 0 = derived from N and phi
  double phi = 0.56;          // volume fraction N (pi/6) d^3 / L^3
  std::uint64_t seed = 1;     // seeds the packing and the thermal noise
  std::string init = "pack";  // "pack" or a path to a LAMMPS data file (atom_style sphere)
};

struct FlowParams {
  double rate = 5.0;  // shear rate; u = rate * z * x_hat
  // Stress control (docs/numerics.md, "Stress-controlled shear"): sigma_xz imposed, the rate its
  // response, relaxed towards it on stress_tau; 0 = rate control.
  double stress = 0.0;
  double stress_tau = 1.0;
};

struct ContactParams {
  bool enabled = true;
  double k0 = 1e7;        // k = k0 * rate
  double k = 0.0;         // absolute stiffness; > 0 overrides k0 * rate (needed when rate = 0)
  double kt_ratio = 1.0;  // k_t = kt_ratio * k (paper: k_t = k)
  double mu = 1.0;        // Coulomb coefficient; 0 switches friction off entirely
  // Normal dashpot inside contact, as a damping ratio of the pair's spring: 2 damping_ratio
  // sqrt(k m/2); 0 = none (the paper's text), >= 1 = no rebound (docs/science.md, section 2).
  double damping_ratio = 0.0;
};

struct LubricationParams {
  bool enabled = true;
  double delta = 1e-3;       // regularisation delta_r: 1/xi -> 1/(xi + delta) (model.md 1.1)
  double max_gap = 0.5;      // cutoff in reduced gap xi = h / a (r < 1.25 d)
  bool log_terms = true;     // shear, coupling and pump modes (log(1/xi))
  std::string pump = "jo";   // "jo" (c_p = a^3 L / 10), "lammps" (a^3 L / 40) or "none"
  bool squeeze_log = false;  // LAMMPS' extra (9/40) log(1/xi) in the squeeze mode
};

// The electrostatic double-layer repulsion of Mari et al. 2014 (model.md §1.6): force exp(-h/length)
// at gap h >= 0, force inside contact. force = 0 switches it off (nothing is computed).
struct RepulsionParams {
  double force = 0.0;     // F_R, the normal force at contact (kT/d); 0 = off
  double length = 0.025;  // lambda, the screening length in d (LF-DEM's 0.05 a)
};

struct DragParams {
  double eta0 = 1.0;              // solvent viscosity; zeta = 3 pi eta0 d
  std::string rotation = "flow";  // rotational drag towards Omega = (0, rate/2, 0) ("flow") or 0 ("zero")
};

struct ThermalParams {
  double kT = 1.0;                // 0 = athermal: no random numbers are drawn
  bool lubrication_noise = true;  // pairwise noise on the lubrication modes: off breaks FDT (scene_warnings)
  std::string noise = "uniform";  // "uniform" (variance-matched, as LAMMPS) or "gaussian"
};

struct IntegratorParams {
  std::string type = "verlet";  // "verlet" (BAOAB), "implicit" (drag + lubrication implicit) or "overdamped"
  double dt = 0.0;              // 0 = "auto": safety * the type's stiffest time scale (docs/numerics.md)
  double safety = 0.035;        // fraction of that time scale used as dt when dt = auto
  // > 0 (with dt = auto): dt_auto x 4, 2 or 1, the largest whose measured bias is below this fraction
  // of the statistical error the run's averages will have (run/dt_from_error.hpp, docs/numerics.md)
  double dt_error = 0.0;
  double dt_settle = 0.5;  // strain sheared at the largest candidate before the shadow, away from the packing
  double dt_window = 0.2;  // strain of the paired shadow runs that measure the bias
  double dt_chosen = 0.0;  // not a key: the step dt_error chose, set before the engine is built
  double skin = 0.05;      // Verlet-list skin in d (bench/RESULTS.md, skin: as fast as any of 0.03-0.15)
  // verlet only: the normal dashpots (squeeze, contact) in the force pass ("explicit") or solved
  // exactly pair by pair in a sub-step of their own ("exact", docs/numerics.md)
  std::string pair_dissipation = "explicit";
  // implicit and overdamped only
  double theta = 1.0;         // implicit: weight of the new velocity in the dissipative forces (1 = backward Euler)
  std::string solver = "cg";  // "cg" (Jacobi-preconditioned, warm-started) or "ldlt" (sparse Cholesky)
  double tolerance = 1e-8;    // CG: relative residual |b - A x| / |b|
  int max_iterations = 5000;  // CG: iterations before the step fails (exit 3)
};

struct RunParams {
  double strain = 2.0;          // total strain to simulate
  double strain_min = 1.0;      // averages use samples with strain > strain_min
  double progress_every = 1.0;  // seconds between progress lines
  bool check_dt = false;        // after the run, rerun a window at dt and dt/2 from the final state
  double check_window = 0.5;    // strain (time without shear) of that window
  // Stop once the relative standard error of eta_r is at most target_error (0 = never), checked
  // after strain_min + strain_window, never past strain (docs/numerics.md "Time where the error is").
  double target_error = 0.0;
  double strain_window = 2.0;
  // The same for the percolation figures of the k-neighbour clusters at k = target_k (0 = not
  // asked): the absolute standard errors of R_k and P_k and the relative one of S_k. Every target
  // asked must hold at one check for the run to stop (run/stop_rule.hpp).
  double target_R_error = 0.0;
  double target_P_error = 0.0;
  double target_S_error = 0.0;
  int target_k = 4;
};

struct OutputParams {
  std::string file = "thicken.h5";
  double sample_every = 0.01;     // strain between time-series samples
  int stress_every = 1;           // steps between stress evaluations averaged into a sample
  double checkpoint_every = 0.0;  // strain; 0 = none
  double trajectory_every = 0.0;  // strain; 0 = no trajectory
};

struct AnalysisParams {
  bool enabled = true;
  std::vector<int> k = {2, 3, 4, 5, 6};
  double slab_width = 0.45;        // slabs thinner than this (paper: 0.45 d)
  std::string criterion = "slab";  // "slab" or "wrap" for R_k
  bool kcore = false;              // also compute k-cores (Sedes et al. 2022)
  double sample_every = 0.05;      // strain between analysed snapshots
  int queue = 4;                   // bounded hand-off capacity (snapshots)
  int welch_segment = 256;         // samples per Welch segment for the stress spectrum
};

// Switches that reproduce the LAMMPS peer's artefacts (docs/validation.md), for like-for-like
// comparison only: each one departs from model.md, and the run says so (io::scene_warnings).
struct ValidationParams {
  bool lammps_rotation = false;  // rotation reference 0.5 rate Lz instead of 0.5 rate (pair_lubricate.cpp)
  bool boundary_noise =
      false;  // pairs across a periodic face: independent noise on each sphere (pair brownian, newton off)
  bool one_body_stresslet = false;  // FLD's one-body stresslet RS0 E in the virial: + 2.5 phi in eta_r
  bool unsymmetrised_xz = false;    // xz = sum dx F_z as LAMMPS' pxz, not the symmetric part
  bool gap_clamp = false;  // resistances at max(xi, delta) instead of max(xi, 0) + delta (pair_lubricate/brownian)
  bool contact_point_flow = false;  // lubrication sees the imposed flow at the contact points, a n from each centre
  bool friction_cap_with_dashpot = false;  // Coulomb cap mu |spring + dashpot| (gran/hooke/history), not mu k overlap
};

struct Scene {
  SystemParams system;
  FlowParams flow;
  ContactParams contact;
  LubricationParams lubrication;
  RepulsionParams repulsion;
  DragParams drag;
  ThermalParams thermal;
  IntegratorParams integrator;
  RunParams run;
  OutputParams output;
  AnalysisParams analysis;
  ValidationParams validation;
  std::string source = "<defaults>";  // the file it came from, for error messages
  std::vector<std::string> given;  // the keys the file or --set set (the others are defaults or derived), for messages
};

}  // namespace thicken
