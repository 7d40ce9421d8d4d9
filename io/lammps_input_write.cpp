#include "io/lammps_input_write.hpp"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "engine/errors.hpp"
#include "io/replace_file.hpp"
#include "io/scene.hpp"
#include "io/version.hpp"

namespace thicken::io {

namespace {

constexpr double kPi = 3.14159265358979323846;

// LAMMPS' RanMars takes seeds in (0, 9e8]; each rank adds its number to it.
long lammps_seed(std::uint64_t seed) { return 1 + static_cast<long>(seed % 899999000ULL); }

bool has_brownian(const Physics& ph) { return ph.thermal && ph.eta0 > 0; }
// pair brownian and lubricate refuse log terms without the pair modes (flaglog 1 forces flagHI 1),
// so without pair noise the one-body noise comes with flaglog 0.
int brownian_flaglog(const Physics& ph) { return ph.lubrication_noise && ph.log_terms ? 1 : 0; }
int lubricate_flaglog(const Physics& ph) { return ph.lubrication && ph.log_terms ? 1 : 0; }

}  // namespace

std::vector<LammpsDifference> lammps_differences(const Scene& s, const Physics& ph) {
  if (s.integrator.type != "verlet")
    throw InputError(fmt::format(
        "{}: integrator.type: \"{}\" has no LAMMPS equivalent (stock LAMMPS integrates these styles with "
        "nve/sphere, an explicit inertial step); export with --set integrator.type=\"verlet\" and a dt it can take",
        s.source, s.integrator.type));
  // Neither has a stock LAMMPS style beside the peer's: refused rather than left out.
  if (ph.stress_controlled())
    throw InputError(
        fmt::format("{}: flow.stress: the peer's fix deform imposes a rate; export a rate-controlled "
                    "scene (flow.rate) instead",
                    s.source));
  if (ph.repulsion)
    throw InputError(
        fmt::format("{}: repulsion.force: the peer's pair styles have no double-layer repulsion; "
                    "export with --set repulsion.force=0",
                    s.source));
  std::vector<LammpsDifference> d;
  const bool drag = ph.eta0 > 0, shear = ph.rate > 0;
  const double a = ph.radius;
  d.push_back(
      {fmt::format("Time stepping: LAMMPS' nve/sphere is velocity Verlet with the Stokes drag{} as forces "
                   "of the half-step velocities; thicken's verlet is BAOAB, the drag{} an exact "
                   "Ornstein-Uhlenbeck step between the half drifts. They differ at O(dt zeta/m) = {:.2g}",
                   ph.thermal ? " and its noise" : "", ph.thermal ? " and its noise" : "", ph.dt * ph.zeta / ph.mass),
       ""});
  if (has_brownian(ph)) {
    d.push_back({fmt::format("Random numbers: pair brownian draws uniform numbers from RanMars (seed {} + MPI rank), "
                             "thicken from Philox (system.seed = {}): other realisations of the same noise, so "
                             "compare averages, not trajectories",
                             lammps_seed(s.system.seed), s.system.seed),
                 ""});
    if (ph.gaussian_noise)
      d.push_back(
          {"Noise distribution: LAMMPS' random forces are uniform with the Gaussian's variance, thicken's "
           "Gaussian (thermal.noise = \"gaussian\")",
           "thermal.noise=\"uniform\""});
    if (!(ph.lubrication_noise && ph.log_terms))
      d.push_back(
          {"One-body rotational noise: pair brownian gives the spins random torques only with its log terms, "
           "which it refuses without the pair modes (flaglog 1 forces flagHI 1); here it runs with flaglog 0, "
           "so lubricate's rotational drag has no noise and the spins run colder than kT",
           ""});
  }
  if (drag && shear && !s.validation.lammps_rotation)
    d.push_back(
        {fmt::format("Rotation reference: lubricate takes the flow's spin as 0.5 h_rate[4] = 0.5 rate Lz = {:.6g} "
                     "(pair_lubricate.cpp: omega[i][1] -= 0.5*h_rate[4]) in the one-body torque{}, thicken {:.6g} "
                     "(drag.rotation = \"{}\"; docs/validation.md section 1)",
                     0.5 * ph.rate * s.system.L, ph.lubrication && ph.log_terms ? " and in the pair modes" : "",
                     ph.drag_spin_y, s.drag.rotation),
         "validation.lammps_rotation=true"});
  if (drag && shear && !(s.validation.one_body_stresslet && ph.lubrication))
    d.push_back(
        {fmt::format("One-body stresslet: lubricate (flagfld 1) adds RS0 E per sphere to the virial, RS0 = (20/3) pi "
                     "eta0 a^3: sxz larger by 2.5 phi eta0 rate = {:.6g} (eta_r by 2.5 phi = {:.6g}) at every step",
                     2.5 * s.system.phi * ph.eta0 * ph.rate, 2.5 * s.system.phi),
         ph.lubrication ? "validation.one_body_stresslet=true" : ""});
  if (!s.validation.unsymmetrised_xz)
    d.push_back(
        {"Shear stress: LAMMPS' pxz is (1/V) sum dx F_z (ev_tally_xyz), thicken's xz the symmetric part; they "
         "differ by the antisymmetric part of the tangential pair forces' virial",
         "validation.unsymmetrised_xz=true"});
  if (ph.lubrication_noise && s.validation.boundary_noise)
    d.push_back(
        {"Pair noise across boundaries: with newton off (validation.boundary_noise) pair brownian draws "
         "independent noise on the two spheres of every pair whose second sphere is a ghost, across a periodic "
         "face or an MPI rank's boundary; thicken's switch acts on the pairs across its box faces only",
         ""});
  if (ph.lubrication) {
    if (!s.validation.gap_clamp)
      d.push_back(
          {fmt::format(
               "Gap regularisation: lubricate{} clamps the gap, coefficients at xi = delta = {:g} for "
               "every r < {:.6g} (cut_inner), and stay on in contact; thicken shifts, coefficients at max(xi, 0) "
               "+ delta: equal at contact, up to a factor 2 apart in the squeeze for 0 < xi < delta",
               ph.lubrication_noise ? " (and brownian's pair noise)" : "", ph.lub_delta, 2 * a + ph.lub_delta * a),
           "validation.gap_clamp=true"});
    if (shear && !s.validation.contact_point_flow)
      d.push_back(
          {fmt::format("Flow at the contact points: lubricate evaluates the imposed flow at the points a n from each "
                       "centre (- Ef.xl), thicken takes the total relative surface velocity: they differ by "
                       "(r/a - 2)(E + Omega).a n, 0 at contact and up to {:.3g} d rate at the cutoff",
                       ph.lub_max_gap * a),
           "validation.contact_point_flow=true"});
    if (ph.log_terms && s.lubrication.pump != "lammps")
      d.push_back(
          {fmt::format("Pump torque: lubricate's coefficient is a^3 L/40, thicken's {} (lubrication.pump = \"{}\")",
                       s.lubrication.pump == "jo" ? "a^3 L/10 (Jeffrey-Onishi)" : "0", s.lubrication.pump),
           "lubrication.pump=\"lammps\""});
    if (ph.log_terms != ph.squeeze_log)
      d.push_back({ph.log_terms
                       ? "Squeeze mode: lubricate adds (9/40) log(1/xi) to it with its log terms, thicken does "
                         "not (lubrication.squeeze_log = false)"
                       : "Squeeze mode: thicken adds (9/40) log(1/xi) (lubrication.squeeze_log = true), "
                         "lubricate does so only with its log terms, off here",
                   ph.log_terms ? "lubrication.squeeze_log=true" : "lubrication.squeeze_log=false"});
  }
  return d;
}

LammpsInput make_lammps_input(const Scene& s, const Physics& ph, const LammpsExportFiles& files) {
  LammpsInput in;
  in.differences = lammps_differences(s, ph);
  in.dt = ph.dt;
  in.steps = ph.steps_of(s.run.strain);
  in.sample_every = ph.steps_between(s.output.sample_every);  // thicken's own cadence (run/cadence.cpp)
  in.dump_every = ph.steps_between(s.analysis.sample_every);
  // fix ave/time needs its sampling period to divide the sample's length.
  auto stress_every = static_cast<std::uint64_t>(std::max(1, s.output.stress_every));
  while (in.sample_every % stress_every != 0) --stress_every;

  const bool shear = ph.rate > 0, drag = ph.eta0 > 0, brownian = has_brownian(ph);
  const double a = ph.radius;
  const double cut_inner = 2 * a + ph.lub_delta * a;
  const double cut = ph.lubrication ? 2 * a + ph.lub_max_gap * a : 2 * a + 0.5 * a;
  const bool newton_off = ph.lubrication_noise && s.validation.boundary_noise;
  const double V = s.system.L * s.system.L * s.system.L;

  std::string t;
  auto line = [&](const std::string& l) { t += l + "\n"; };
  line(fmt::format("# LAMMPS input written by `thicken export lammps` (thicken {}, {}) from {}", thicken_version(),
                   git_revision(), files.scene_label.empty() ? s.source : files.scene_label));
  line(fmt::format("# N {}, L {:.10g}, phi {:.6g}, rate {:g}, k {:g}, eta0 {:g}, kT {:g}, dt {:g}: {} steps = {} {:g}",
                   s.system.N, s.system.L, s.system.phi, ph.rate, ph.kn, ph.eta0, ph.kT, ph.dt, in.steps,
                   shear ? "strain" : "time", s.run.strain));
  line("# Run it where it lies:  mpirun -np 2 lmp -in in.lammps   (or lmp -in in.lammps)");
  line(fmt::format("# Its dump for thicken:  thicken analyze {} --dt {} --rate {}", files.dump, ph.dt, ph.rate));
  line("# Change the length or the cadence with -var nsteps S, -var sample_every S, -var dump_every S, -var seed S.");
  line("#");
  line("# Differences from thicken's run of the same scene (docs/export.md). \"thicken: --set K=V\" names the");
  line("# scene setting that makes thicken do what LAMMPS does; \"no switch\" says there is none.");
  for (std::size_t i = 0; i < in.differences.size(); ++i) {
    const auto& dif = in.differences[i];
    line(fmt::format("#  {}. {}.", i + 1, dif.what));
    line(dif.match.empty() ? "#     No switch." : fmt::format("#     thicken: --set {}", dif.match));
  }
  line("#");
  line("# The thicken scene (resolved):");
  for (const auto& [key, value] : scene_flat(s)) {
    const std::string table = key.substr(0, key.find('.'));
    if (table == "output" || table == "analysis" || (table == "run" && key != "run.strain")) continue;
    line(fmt::format("#   {} = {}", key, value));
  }
  line("");
  line("units lj");
  line("atom_style sphere");
  line("dimension 3");
  line("boundary p p p");
  line(newton_off ? "newton off   # validation.boundary_noise: pair brownian's independent noise across ghosts"
                  : "newton on    # pair brownian's noise equal and opposite on every pair (newton off breaks it)");
  line("comm_modify vel yes");
  line(fmt::format("read_data {}   # thicken's start: v on the flow (rate z, 0, 0), omega (0, {:.6g}, 0)", files.data,
                   ph.omega_flow_y()));
  if (shear) line("change_box all triclinic");
  line("");
  line(fmt::format("variable nsteps index {}", in.steps));
  line(
      fmt::format("variable sample_every index {}   # steps per stress sample (output.sample_every)", in.sample_every));
  line(fmt::format(
      "variable stress_every index {}   # steps between stress evaluations in a sample (output.stress_every)",
      stress_every));
  line(fmt::format("variable dump_every index {}   # steps per dump frame (analysis.sample_every)", in.dump_every));
  if (brownian) line(fmt::format("variable seed index {}", lammps_seed(s.system.seed)));
  line("");

  // Pair styles: one per active term of the model.
  std::vector<std::string> styles, names;
  if (ph.contact) {
    // kn kt gamma_n gamma_t xmu dampflag: Hookean, Coulomb cap mu kn delta, no dashpot (model.md 1.2, 1.3).
    styles.push_back(fmt::format("gran/hooke/history {} {} 0.0 0.0 {} 0", ph.kn, ph.friction ? ph.kt : 0.0,
                                 ph.friction ? ph.mu : 0.0));
    names.push_back("gran/hooke/history");
  }
  if (drag) {
    // mu flaglog flagfld cut_inner cutoff flagHI flagVF: Stokes drag towards the flow (flagfld 1), the
    // pair modes when lubrication is on (flagHI), no volume-fraction correction (model.md 1.4).
    styles.push_back(fmt::format("lubricate {} {} 1 {:.12g} {:.12g} {} 0", ph.eta0, lubricate_flaglog(ph), cut_inner,
                                 cut, ph.lubrication ? 1 : 0));
    names.push_back("lubricate");
  }
  if (brownian) {
    // mu flaglog flagfld cut_inner cutoff kT seed flagHI flagVF: one-body noise on the drag, pair noise on
    // the lubrication modes (model.md 1.5).
    styles.push_back(fmt::format("brownian {} {} 1 {:.12g} {:.12g} {} ${{seed}} {} 0", ph.eta0, brownian_flaglog(ph),
                                 cut_inner, cut, ph.kT, ph.lubrication_noise ? 1 : 0));
    names.push_back("brownian");
  }
  if (styles.empty()) {
    line("pair_style zero 1.0   # no pair term: contact, drag and lubrication are all off");
    line("pair_coeff * *");
  } else {
    std::string ps = "pair_style hybrid/overlay";
    for (const auto& st : styles) ps += " " + st;
    line(ps);
    for (const auto& n : names) line(fmt::format("pair_coeff * * {}", n));
  }
  line("neighbor 0.2 bin   # the list's skin: speed only, not physics");
  line("neigh_modify every 1 delay 0 check yes");
  line("");
  line("fix nve all nve/sphere");
  if (shear) {
    line(fmt::format("fix shear all deform 1 xz erate {} remap v flip yes   # u = rate z x, Lees-Edwards", ph.rate));
    line("compute t all temp/deform   # kinetic stress of the velocities less the flow's");
  } else {
    line("compute t all temp");
  }
  line(fmt::format("timestep {}", ph.dt));
  line("");
  line("# Stress in kT/d^3 (thicken's sign: sxz = -pxz), the total and by pair style, averaged over each sample");
  line("# as thicken's /timeseries/stress is. gran/hooke/history holds thicken's contact and friction terms.");
  line("compute p all pressure t");
  line("compute p_kinetic all pressure t ke");
  std::vector<std::string> cols = {"sxz"};
  line("variable sxz equal -c_p[5]");
  line("variable sxz_kinetic equal -c_p_kinetic[5]");
  cols.push_back("sxz_kinetic");
  const char* term_name[3] = {"contact", "lubrication", "brownian"};
  const char* style_name[3] = {"gran/hooke/history", "lubricate", "brownian"};
  for (int k = 0; k < 3; ++k) {
    bool on = false;
    for (const auto& n : names) on |= n == style_name[k];
    if (!on) continue;
    line(fmt::format("compute p_{} all pressure NULL pair/hybrid {}", term_name[k], style_name[k]));
    line(fmt::format("variable sxz_{0} equal -c_p_{0}[5]", term_name[k]));
    cols.push_back(fmt::format("sxz_{}", term_name[k]));
  }
  std::string thermo_cols;
  if (shear && drag) {
    line(fmt::format("variable eta_r equal v_sxz/({})   # sigma_xz / (eta0 rate), without the solvent's 1",
                     ph.eta0 * ph.rate));
    thermo_cols = " v_eta_r";
  }
  std::string ave =
      fmt::format("fix stress all ave/time ${{stress_every}} $(v_sample_every/v_stress_every) ${{sample_every}}");
  for (const auto& c : cols) ave += " v_" + c;
  line(ave + " file " + files.stress);
  line(fmt::format("thermo_style custom step time v_sxz{}", thermo_cols));
  line("thermo ${sample_every}");
  line("thermo_modify flush yes lost error");
  line("");
  line(
      fmt::format("# Per-particle stress times volume (compute stress/atom, sign of sxz: its sum over particles / V = "
                  "-p,\n# V = {:.10g}) and",
                  V));
  line("# positions for `thicken analyze` (io/lammps_dump_read.cpp reads id type x y z radius, skips the rest)");
  line("compute s all stress/atom t");
  line(
      fmt::format("dump d all custom ${{dump_every}} {} id type x y z radius c_s[1] c_s[2] c_s[3] c_s[4] c_s[5] c_s[6]",
                  files.dump));
  line("dump_modify d sort id format float %.12g");
  line("");
  line("run ${nsteps}");
  in.text = std::move(t);
  return in;
}

void write_text_file(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    if (!out) throw InputError(fmt::format("{}: cannot write the file", path));
    out << text;
    if (!out) throw InputError(fmt::format("{}: writing the file failed", path));
  }
  if (const auto ec = replace_file(tmp, path))
    throw InputError(fmt::format("{}: cannot write the file: {}", path, ec.message()));
}

}  // namespace thicken::io
