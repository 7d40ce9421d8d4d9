// Derived values and range checks of a scene (docs/scenes.md lists every rule).
#include "io/scene_resolve.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include "engine/errors.hpp"
#include "engine/packing.hpp"
#include "engine/physics.hpp"
#include "io/lammps_data.hpp"
#include "io/message_text.hpp"
#include "io/output_path.hpp"
#include "io/scene_keys.hpp"

namespace thicken::io::detail {
namespace {

constexpr double kBytesPerParticle = 1024.0;              // positions, velocities, forces, lists, contacts
constexpr double kSphereVolume = std::numbers::pi / 6.0;  // d = 1

class Checker {
 public:
  Checker(const Origins& given, const std::string& path) : given_(given), path_(path) {}

  bool given(const std::string& key) const { return given_.count(key) > 0; }
  // Where to point for a key: where it was set, else the scene file (a default that clashes).
  std::string where(const std::string& key) const {
    const auto it = given_.find(key);
    if (it != given_.end()) return it->second.where;
    return path_.empty() ? "<defaults>" : path_;
  }
  [[noreturn]] void fail(const std::string& key, const std::string& reason) const {
    throw InputError(one_line(fmt::format("{}: {}: {}", where(key), key, reason)));
  }
  void require(bool ok, const std::string& key, const std::string& reason) const {
    if (!ok) fail(key, reason);
  }
  void one_of(const std::string& value, std::initializer_list<const char*> allowed, const std::string& key) const {
    for (const char* a : allowed)
      if (value == a) return;
    std::string list;
    for (const char* a : allowed) list += fmt::format("{}\"{}\"", list.empty() ? "" : ", ", a);
    fail(key, fmt::format("\"{}\" is not one of {}", clip(value), list));
  }

 private:
  const Origins& given_;
  std::string path_;
};

std::string gb(double bytes) { return fmt::format("{:.3g} GB", bytes / 1e9); }

// A relative init path is relative to the scene file's folder when the file gave it (so scenes can
// ship next to their data), and to the working directory when it came from --set.
void resolve_init(Scene& s, const Origins& given, const std::string& scene_path, const Checker& c) {
  namespace fs = std::filesystem;
  if (s.system.init == "pack") return;
  if (const int ch = control_character(s.system.init); ch >= 0)
    c.fail("system.init",
           fmt::format("the path holds the control character \\x{:02x} {}", ch, kControlCharacterReason));
  c.require(!s.system.init.empty(), "system.init", "must be \"pack\" or the path of a LAMMPS data file");
  fs::path p(s.system.init);
  const auto it = given.find("system.init");
  if (p.is_relative() && it != given.end() && it->second.from_file) p = fs::path(scene_path).parent_path() / p;
  std::error_code ec;
  p = fs::absolute(p, ec).lexically_normal();
  if (fs::exists(p, ec) && !fs::is_regular_file(p, ec))
    c.fail("system.init", fmt::format("'{}' is not a regular file (a folder, a device or a pipe)", p.string()));
  if (!fs::is_regular_file(p, ec))
    c.fail("system.init", fmt::format("LAMMPS data file '{}' not found ({})", p.string(),
                                      it != given.end() && it->second.from_file
                                          ? "relative paths in a scene file are relative to the scene file's folder"
                                          : "a relative path given with --set is relative to the working directory"));
  s.system.init = p.string();

  LammpsData head;
  try {
    head = read_lammps_data_header(s.system.init);
  } catch (const InputError& e) {
    c.fail("system.init", e.what());
  }
  const double Lx = head.length(0);
  for (int a = 1; a < 3; ++a)
    if (std::abs(head.length(a) - Lx) > 1e-9 * Lx)
      c.fail("system.init", fmt::format("'{}' has a box of {} x {} x {}; thicken needs a cubic box", s.system.init,
                                        head.length(0), head.length(1), head.length(2)));
  if (head.xy != 0 || head.xz != 0 || head.yz != 0)
    c.fail("system.init", fmt::format("'{}' has a tilted box (xy xz yz = {} {} {}); start from an "
                                      "orthogonal box",
                                      s.system.init, head.xy, head.xz, head.yz));
  // The file decides N and L; a scene that also gives them must agree.
  if (c.given("system.N") && s.system.N != head.natoms)
    c.fail("system.N", fmt::format("N = {} but system.init '{}' has {} atoms; omit system.N", s.system.N, s.system.init,
                                   head.natoms));
  if (c.given("system.L") && s.system.L != 0 && std::abs(s.system.L - Lx) > 1e-9 * Lx)
    c.fail("system.L", fmt::format("L = {} but system.init '{}' has a box edge of {}; omit system.L", s.system.L,
                                   s.system.init, Lx));
  s.system.N = head.natoms;
  s.system.L = Lx;
}

// Exactly two of N, L, phi determine the third (docs/scenes.md, "system"): afterwards all three
// are set and consistent.
void resolve_size(Scene& s, const Checker& c, bool from_file) {
  auto& sys = s.system;
  const bool L_given = from_file || (c.given("system.L") && sys.L != 0);
  const bool N_given = from_file || (c.given("system.N") && !(L_given && sys.N == 0));
  const bool phi_given = c.given("system.phi");
  c.require(sys.L >= 0, "system.L", fmt::format("must be > 0 (or 0 to derive it from N and phi), got {}", sys.L));
  if (!L_given || !N_given) c.require(sys.phi > 0, "system.phi", fmt::format("must be > 0, got {}", sys.phi));

  if (L_given && N_given) {
    c.require(sys.N >= 1, "system.N", fmt::format("must be >= 1, got {}", sys.N));
    const double phi = sys.N * kSphereVolume / (sys.L * sys.L * sys.L);
    if (phi_given && !from_file && std::abs(sys.phi - phi) > 1e-6 * phi)
      c.fail("system.phi", fmt::format("phi = {} disagrees with N = {} and L = {}, which give phi = {:.10g}; "
                                       "give only two of N, L and phi (system.L = 0 derives L)",
                                       sys.phi, sys.N, sys.L, phi));
    if (phi_given && from_file && std::abs(sys.phi - phi) > 1e-6 * phi)
      c.fail("system.phi", fmt::format("phi = {} disagrees with system.init '{}', which has phi = {:.10g}; "
                                       "omit system.phi",
                                       sys.phi, sys.init, phi));
    // Keep a given phi that agrees, so that the resolved scene reads back bit for bit.
    if (!phi_given) sys.phi = phi;
  } else if (L_given) {
    const double n = sys.phi * sys.L * sys.L * sys.L / kSphereVolume;
    c.require(n >= 0.5, "system.L", fmt::format("L = {} holds no particle at phi = {}", sys.L, sys.phi));
    // llround of more than 2^63 is undefined; the engine indexes particles with 32-bit integers.
    c.require(n < 2147483647.0, "system.L",
              fmt::format("L = {} holds {:.3g} particles at phi = {}, more than 2^31", sys.L, n, sys.phi));
    sys.N = static_cast<std::int64_t>(std::llround(n));
    sys.phi = sys.N * kSphereVolume / (sys.L * sys.L * sys.L);  // the phi actually simulated
  } else {
    c.require(sys.N >= 1, "system.N", fmt::format("must be >= 1, got {}", sys.N));
    sys.L = std::cbrt(sys.N * kSphereVolume / sys.phi);
  }
}

void check_system(const Scene& s, const Checker& c) {
  const auto& sys = s.system;
  const std::string size_key = c.given("system.L") ? "system.L" : "system.N";
  // The thermal noise's Philox4x32 key holds 32 bits of the seed (engine/thermal_noise.hpp).
  c.require(sys.seed < (std::uint64_t(1) << 32), "system.seed",
            fmt::format("must be < 2^32 = 4294967296, got {}", sys.seed));
  if (sys.init == "pack")
    c.require(sys.phi > 0 && sys.phi <= kRandomClosePacking, c.given("system.phi") ? "system.phi" : size_key,
              fmt::format("phi = {:.6g} is outside (0, {}] that the packing generator can reach (random close "
                          "packing)",
                          sys.phi, kRandomClosePacking));
  if (const double avail = mem_available(); avail > 0) {
    const double need = static_cast<double>(sys.N) * kBytesPerParticle;
    const bool from_init = sys.init != "pack";  // the count came from the data file's header
    c.require(need <= avail,
              from_init             ? "system.init"
              : c.given("system.N") ? "system.N"
                                    : size_key,
              fmt::format("N = {}{} needs about {} (~1 KB per particle) but only {} is available", sys.N,
                          from_init ? fmt::format(" (the atom count of '{}')", sys.init) : "", gb(need), gb(avail)));
  }
  // The minimum image must see each pair once: the box spans at least two interaction ranges.
  double reach = s.lubrication.enabled ? 1.0 + s.lubrication.max_gap / 2.0 : 1.0;
  if (s.repulsion.force > 0) reach = std::max(reach, 1.0 + kRepulsionReach * s.repulsion.length);
  const double range = reach + s.integrator.skin;
  c.require(sys.L >= 2.0 * range, size_key,
            fmt::format("box edge L = {:.6g} (N = {}, phi = {:.6g}) is smaller than twice the interaction "
                        "range 2*({} + skin {}) = {}",
                        sys.L, sys.N, sys.phi, reach, s.integrator.skin, 2.0 * range));
}

// Stress control (flow.stress > 0): the rate is the response, so a given rate contradicts it; the
// resolved scene stores rate = 0 (and reads back the same). What the controller cannot carry yet
// is refused by name.
void resolve_flow(Scene& s, const Checker& c) {
  const auto& f = s.flow;
  c.require(f.stress >= 0, "flow.stress", fmt::format("must be >= 0 (0 = rate control), got {}", f.stress));
  c.require(f.stress_tau > 0, "flow.stress_tau", fmt::format("must be > 0, got {}", f.stress_tau));
  if (!(f.stress > 0)) return;
  if (c.given("flow.rate") && f.rate != 0)
    c.fail("flow.stress", fmt::format("give flow.rate or flow.stress, not both: under stress control the rate is "
                                      "the response (flow.rate = {} is given too)",
                                      f.rate));
  s.flow.rate = 0.0;
  c.require(s.drag.eta0 > 0, "drag.eta0", "must be > 0 under stress control (flow.stress): eta_r needs a solvent");
  if (s.contact.enabled)
    c.require(s.contact.k > 0, "contact.k",
              "must be > 0 under stress control (flow.stress): k = k0 * rate would follow the response rate");
  c.require(s.integrator.type == "verlet" && s.integrator.pair_dissipation == "explicit", "integrator.type",
            "stress control (flow.stress) steps with integrator.type = \"verlet\" and pair_dissipation = "
            "\"explicit\" only");
  c.require(s.output.checkpoint_every == 0, "output.checkpoint_every",
            "must be 0 under stress control (flow.stress): checkpoints do not hold the controller's rate yet");
  c.require(!s.run.check_dt, "run.check_dt",
            "is not available under stress control (flow.stress): it reruns at a fixed rate");
  c.require(!s.validation.lammps_rotation, "validation.lammps_rotation",
            "is not available under stress control (flow.stress): the peer's spin shift is fixed at the start rate");
}

void check_physics(const Scene& s, const Checker& c) {
  c.require(s.flow.rate >= 0, "flow.rate", fmt::format("must be >= 0, got {}", s.flow.rate));

  const auto& ct = s.contact;
  c.require(ct.k >= 0, "contact.k", fmt::format("must be >= 0 (0 = use k0 * rate), got {}", ct.k));
  c.require(ct.kt_ratio >= 0, "contact.kt_ratio", fmt::format("must be >= 0, got {}", ct.kt_ratio));
  c.require(ct.mu >= 0, "contact.mu", fmt::format("must be >= 0, got {}", ct.mu));
  c.require(ct.damping_ratio >= 0, "contact.damping_ratio",
            fmt::format("must be >= 0 (0 = no dashpot), got {}", ct.damping_ratio));
  if (ct.enabled && ct.k == 0) {
    if (s.flow.rate > 0)
      c.require(ct.k0 > 0, "contact.k0", fmt::format("must be > 0 (k = k0 * rate), got {}", ct.k0));
    else
      c.fail("contact.k", "must be > 0 when flow.rate = 0 (k = k0 * rate would be 0)");
  }

  const auto& lu = s.lubrication;
  c.require(lu.delta > 0, "lubrication.delta", fmt::format("must be > 0, got {}", lu.delta));
  c.require(lu.max_gap > 0, "lubrication.max_gap", fmt::format("must be > 0, got {}", lu.max_gap));
  // log(1/xi) changes sign at xi = 1 (model.md 1.1): LF-DEM refuses it too.
  if (lu.log_terms)
    c.require(lu.max_gap < 1, "lubrication.max_gap",
              fmt::format("must be < 1 with log_terms = true (log(1/xi) changes sign at 1), got {}", lu.max_gap));
  c.one_of(lu.pump, {"jo", "lammps", "none"}, "lubrication.pump");

  const auto& re = s.repulsion;
  c.require(re.force >= 0, "repulsion.force", fmt::format("must be >= 0 (0 = no repulsion), got {}", re.force));
  c.require(re.length > 0, "repulsion.length", fmt::format("must be > 0, got {}", re.length));
  // The repulsion acts out to kRepulsionReach lengths; with lubrication that must fit the
  // lubrication's range, which sets the pair list (without it, the repulsion sets the list itself).
  if (re.force > 0 && s.lubrication.enabled && s.drag.eta0 > 0)
    c.require(kRepulsionReach * re.length <= s.lubrication.max_gap / 2, "repulsion.length",
              fmt::format("its range {} lengths = {:.6g} d exceeds the lubrication range max_gap a = {:.6g} d, which "
                          "sets the pair list: shorten it to at most {:.6g} or raise lubrication.max_gap",
                          kRepulsionReach, kRepulsionReach * re.length, s.lubrication.max_gap / 2,
                          s.lubrication.max_gap / 2 / kRepulsionReach));

  c.require(s.drag.eta0 >= 0, "drag.eta0", fmt::format("must be >= 0, got {}", s.drag.eta0));
  c.one_of(s.drag.rotation, {"flow", "zero"}, "drag.rotation");
  c.one_of(s.thermal.noise, {"uniform", "gaussian"}, "thermal.noise");
  c.require(s.thermal.kT >= 0, "thermal.kT", fmt::format("must be >= 0, got {}", s.thermal.kT));
}

void check_run(const Scene& s, const Checker& c) {
  const auto& in = s.integrator;
  c.one_of(in.type, {"verlet", "implicit", "overdamped"}, "integrator.type");
  c.require(in.dt >= 0, "integrator.dt", fmt::format("must be > 0 or \"auto\", got {}", in.dt));
  c.require(in.safety > 0 && in.safety <= 1, "integrator.safety", fmt::format("must be in (0, 1], got {}", in.safety));
  c.require(in.skin >= 0, "integrator.skin", fmt::format("must be >= 0, got {}", in.skin));
  c.require(in.dt_error >= 0 && in.dt_error <= 1, "integrator.dt_error",
            fmt::format("must be in [0, 1] (a fraction of the statistical error; 0 = off), got {}", in.dt_error));
  c.require(in.dt_settle >= 0, "integrator.dt_settle", fmt::format("must be >= 0, got {}", in.dt_settle));
  c.require(in.dt_window > 0, "integrator.dt_window", fmt::format("must be > 0, got {}", in.dt_window));
  if (in.dt_error > 0) {
    // The ladder is built on the automatic step, measured with a Verlet step, from eta_r.
    c.require(in.dt == 0, "integrator.dt_error",
              fmt::format("needs integrator.dt = \"auto\" (the candidates are multiples of it), got dt = {}", in.dt));
    c.require(in.type == "verlet", "integrator.dt_error",
              fmt::format("is measured for integrator.type = \"verlet\" only, got \"{}\"", in.type));
    c.require(s.flow.rate > 0, "integrator.dt_error",
              "needs flow.rate > 0 (the bias is measured on eta_r, undefined without shear)");
  }
  c.require(in.theta >= 0.5 && in.theta <= 1, "integrator.theta",
            fmt::format("must be in [0.5, 1] (unconditionally stable damping), got {}", in.theta));
  c.one_of(in.solver, {"cg", "ldlt"}, "integrator.solver");
  c.one_of(in.pair_dissipation, {"explicit", "exact"}, "integrator.pair_dissipation");
  c.require(in.tolerance > 0 && in.tolerance < 1, "integrator.tolerance",
            fmt::format("must be in (0, 1), got {}", in.tolerance));
  c.require(in.max_iterations >= 1, "integrator.max_iterations",
            fmt::format("must be >= 1, got {}", in.max_iterations));

  c.require(s.run.strain > 0, "run.strain", fmt::format("must be > 0, got {}", s.run.strain));
  c.require(s.run.strain_min >= 0, "run.strain_min", fmt::format("must be >= 0, got {}", s.run.strain_min));
  c.require(s.run.check_window > 0, "run.check_window", fmt::format("must be > 0, got {}", s.run.check_window));
  c.require(s.run.target_error >= 0 && s.run.target_error < 1, "run.target_error",
            fmt::format("must be in [0, 1) (a relative error; 0 = run the whole strain), got {}", s.run.target_error));
  c.require(s.run.strain_window > 0, "run.strain_window", fmt::format("must be > 0, got {}", s.run.strain_window));
  c.require(s.run.target_R_error >= 0 && s.run.target_R_error < 0.5, "run.target_R_error",
            fmt::format("must be in [0, 0.5) (an absolute error of R; 0 = not asked), got {}", s.run.target_R_error));
  c.require(s.run.target_P_error >= 0 && s.run.target_P_error < 0.5, "run.target_P_error",
            fmt::format("must be in [0, 0.5) (an absolute error of P; 0 = not asked), got {}", s.run.target_P_error));
  c.require(s.run.target_S_error >= 0 && s.run.target_S_error < 1, "run.target_S_error",
            fmt::format("must be in [0, 1) (a relative error of S; 0 = not asked), got {}", s.run.target_S_error));
  if (s.run.target_R_error > 0 || s.run.target_P_error > 0 || s.run.target_S_error > 0) {
    const auto& ks = s.analysis.k;
    c.require(s.analysis.enabled && std::find(ks.begin(), ks.end(), s.run.target_k) != ks.end(), "run.target_k",
              fmt::format("the percolation targets need the clusters of k = {}: analysis.enabled and {} in analysis.k",
                          s.run.target_k, s.run.target_k));
  }
  c.require(s.run.progress_every >= 0, "run.progress_every",
            fmt::format("must be >= 0 seconds, got {}", s.run.progress_every));

  const auto& o = s.output;
  c.require(!o.file.empty(), "output.file", "must not be empty");
  if (const int ch = control_character(o.file); ch >= 0)
    c.fail("output.file",
           fmt::format("the name holds the control character \\x{:02x} {}", ch, kControlCharacterReason));
  c.require(o.sample_every > 0, "output.sample_every", fmt::format("must be > 0, got {}", o.sample_every));
  c.require(o.stress_every >= 1, "output.stress_every", fmt::format("must be >= 1, got {}", o.stress_every));
  c.require(o.checkpoint_every >= 0, "output.checkpoint_every",
            fmt::format("must be >= 0 (0 = none), got {}", o.checkpoint_every));
  c.require(o.trajectory_every >= 0, "output.trajectory_every",
            fmt::format("must be >= 0 (0 = none), got {}", o.trajectory_every));

  const auto& a = s.analysis;
  // degree >= k: 12 is the most contacts a sphere among equal spheres can have (the kissing number)
  for (const int k : a.k)
    c.require(k >= 1 && k <= 12, "analysis.k", fmt::format("entries must be contact counts from 1 to 12, got {}", k));
  for (std::size_t i = 0; i < a.k.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      c.require(a.k[i] != a.k[j], "analysis.k", fmt::format("{} is listed twice", a.k[i]));
  c.require(a.slab_width > 0, "analysis.slab_width", fmt::format("must be > 0, got {}", a.slab_width));
  c.one_of(a.criterion, {"slab", "wrap"}, "analysis.criterion");
  c.require(a.sample_every > 0, "analysis.sample_every", fmt::format("must be > 0, got {}", a.sample_every));
  c.require(a.queue >= 1, "analysis.queue", fmt::format("must be >= 1, got {}", a.queue));
  c.require(a.welch_segment >= 2, "analysis.welch_segment", fmt::format("must be >= 2, got {}", a.welch_segment));
}

// The step counter is 64 bits and the clock step * dt a double: a strain (or a cadence) of more
// than 2^53 steps can be neither counted nor timed exactly (run.strain = 1e20 overflowed the count
// to 2^64 - 1 steps and started running).
void check_step_counts(const Scene& s, const Checker& c) {
  Physics ph;
  try {
    ph = make_physics(s);
  } catch (const InputError&) {
    return;  // refused when the run makes its physics, with that reason
  }
  const double per_step = ph.strain_per_step();
  const std::pair<const char*, double> spans[] = {
      {"run.strain", s.run.strain},
      {"output.sample_every", s.output.sample_every},
      {"output.checkpoint_every", s.output.checkpoint_every},
      {"output.trajectory_every", s.output.trajectory_every},
      {"analysis.sample_every", s.analysis.sample_every},
      {"run.check_window", s.run.check_dt ? s.run.check_window : 0.0},
      {"integrator.dt_settle", s.integrator.dt_error > 0 ? s.integrator.dt_settle : 0.0},
      {"integrator.dt_window", s.integrator.dt_error > 0 ? s.integrator.dt_window : 0.0}};
  if (ph.steps_of(s.run.strain) < 1)
    c.fail("run.strain",
           fmt::format("{:g} is less than one step of dt {:.4g}{} (strain {:.3g} a step): nothing would run",
                       s.run.strain, ph.dt, ph.rate > 0 ? fmt::format(" at rate {:g}", ph.rate) : "", per_step));
  for (const auto& [key, span] : spans)
    if (!(span / per_step <= Physics::kMaxSteps))
      c.fail(key, fmt::format("{:g} is {:.3g} steps of dt {:.4g}{}: more than 2^53, which the step counter and the "
                              "clock cannot count exactly",
                              span, span / per_step, ph.dt, ph.rate > 0 ? fmt::format(" at rate {:g}", ph.rate) : ""));
}

}  // namespace

void resolve_scene(Scene& s, const Origins& given, const std::string& scene_path) {
  const Checker c(given, scene_path);
  resolve_init(s, given, scene_path, c);
  resolve_size(s, c, s.system.init != "pack");
  resolve_flow(s, c);
  check_physics(s, c);
  check_run(s, c);
  check_system(s, c);       // the box check needs the validated lubrication and skin values
  check_step_counts(s, c);  // last: the time step needs everything else
}

}  // namespace thicken::io::detail
