#include "apps/run_command.hpp"

#include <fmt/format.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>

#include "analysis/analysis_thread.hpp"
#include "analysis/mean_error.hpp"
#include "analysis/run_summary.hpp"
#include "analysis/welch.hpp"
#include "apps/check_dt.hpp"
#include "apps/engine_snapshot.hpp"
#include "apps/initial_state.hpp"
#include "apps/progress.hpp"
#include "engine/errors.hpp"
#include "engine/simulation.hpp"
#include "io/analysis_output.hpp"
#include "io/checkpoint.hpp"
#include "io/output_lock.hpp"
#include "io/output_path.hpp"
#include "io/resume.hpp"
#include "io/run_output.hpp"
#include "io/summary_estimate.hpp"
#include "io/trajectory.hpp"
#include "io/version.hpp"
#include "io/scene.hpp"

namespace thicken::app {

namespace {

// When things happen, in steps. Without shear, strain-valued keys are read as times.
struct Cadence {
  std::uint64_t total = 0, sample = 1, analysis = 0, trajectory = 0, checkpoint = 0;  // 0: not at all
  int stress = 1;
};

Cadence make_cadence(const Scene& s, const Physics& ph) {
  const double per_step = ph.strain_per_step();
  Cadence c;
  c.total = ph.steps_of(s.run.strain);
  c.sample = std::max<std::uint64_t>(1, std::llround(s.output.sample_every / per_step));
  c.stress = std::max(1, s.output.stress_every);
  if (s.output.trajectory_every > 0)
    c.trajectory = std::max<std::uint64_t>(1, std::llround(s.output.trajectory_every / per_step));
  if (s.output.checkpoint_every > 0)
    c.checkpoint = std::max<std::uint64_t>(1, std::llround(s.output.checkpoint_every / per_step));
  if (s.analysis.enabled) c.analysis = std::max<std::uint64_t>(1, std::llround(s.analysis.sample_every / per_step));
  return c;
}

using analysis::MeanEstimate;

struct Series {
  std::vector<double> strain, time, eta_r, sxz, n1, n2, overlap, contacts;
  bool by_time = false;  // rate 0: the averaging window run.strain_min is a time

  // The values of v (one per sample) past strain_min (in time without shear): what averages use.
  std::vector<double> late(const std::vector<double>& v, double strain_min) const {
    const std::vector<double>& at = by_time ? time : strain;
    std::vector<double> w;
    for (std::size_t i = 0; i < v.size(); ++i)
      if (at[i] > strain_min) w.push_back(v[i]);
    return w;
  }
  double max_overlap() const {
    double m = 0;
    for (double v : overlap) m = std::max(m, v);
    return m;
  }
  const char* axis() const { return by_time ? "time" : "strain"; }
};

// What the summary says instead of a number when there is none.
std::string no_average_reason(const Series& ser, double strain_min) {
  return fmt::format("no sample with {} > run.strain_min = {:g}: no average (run longer than strain_min)",
                     ser.axis(), strain_min);
}
constexpr const char* kEtaRUndefined = "undefined at rate 0: eta_r = sigma_xz / (eta0 rate)";

// The mean and its error (analysis/mean_error.hpp), with the reason in words when there is no value.
MeanEstimate estimate(const Series& ser, const std::vector<double>& v, double strain_min, bool is_eta_r = false) {
  if (is_eta_r && ser.by_time) {
    MeanEstimate e;
    e.method = kEtaRUndefined;
    return e;
  }
  MeanEstimate e = analysis::estimate_mean(ser.late(v, strain_min));
  if (e.n == 0) e.method = no_average_reason(ser, strain_min);
  return e;
}

// 1 + 2.5 phi, or 1 when validation.one_body_stresslet has put 2.5 phi into eta_r already.
double eta_r_total_offset(const Physics& ph, double phi) { return 1.0 + (ph.one_body_stresslet ? 0.0 : 2.5 * phi); }

void write_summary(io::RunOutput& out, const Series& ser, double strain_min, double wall, double psps,
                   std::uint64_t steps, const std::string& status, const Physics& ph, std::size_t n,
                   const SolverStats& solver, std::int64_t list_builds, double phi) {
  auto sum = out.summary();
  auto put = [&](const std::string& name, const std::vector<double>& v, bool is_eta_r = false) {
    io::write_summary_estimate(sum, name, estimate(ser, v, strain_min, is_eta_r));  // 0 and a reason, never a nan
  };
  put("eta_r", ser.eta_r, true);
  // The whole relative viscosity a rheometer sees: the solvent's 1 and, unless the validation
  // switch already put it in eta_r, Einstein's one-body 2.5 phi, which model.md's drag lacks.
  if (const MeanEstimate e = estimate(ser, ser.eta_r, strain_min, true); e.n > 0) {
    const double offset = eta_r_total_offset(ph, phi);
    sum.set_attr("eta_r_total_mean", e.mean + offset);
    sum.set_attr("eta_r_total_error", e.error);
    sum.set_attr("eta_r_total_definition", fmt::format("eta_r + 1 (solvent) + {:.4g} (Einstein's 2.5 phi{})", offset - 1,
                                                       ph.one_body_stresslet ? ", already in eta_r" : ""));
  }
  put("sigma_xz", ser.sxz);
  put("N1", ser.n1);
  put("N2", ser.n2);
  put("mean_contacts", ser.contacts);
  sum.set_attr("max_overlap", ser.max_overlap());
  sum.set_attr("strain_min", strain_min);
  sum.set_attr("averages_over", fmt::format("samples with {} > strain_min", ser.axis()));
  sum.set_attr("wall_s", wall);
  sum.set_attr("particle_steps_per_s", psps);
  sum.set_attr("steps", static_cast<std::int64_t>(steps));
  sum.set_attr("list_builds", list_builds);  // how often the skin was used up (cost, docs/numerics.md)
  sum.set_attr("N", static_cast<std::int64_t>(n));
  sum.set_attr("dt", ph.dt);
  sum.set_attr("status", status);
  sum.set_attr("eta_r_definition", kEtaRDefinition);
  if (solver.solves > 0) {  // implicit and overdamped: the cost of the sparse solves
    sum.set_attr("solver_solves", solver.solves);
    sum.set_attr("solver_iterations_mean", double(solver.iterations) / double(solver.solves));
    sum.set_attr("solver_iterations_max", static_cast<std::int64_t>(solver.max_iterations));
    sum.set_attr("solver_residual_max", solver.max_error);
  }
}

// A start for the constructor from a checkpoint's particles (restore_state then sets everything).
InitialState state_positions(const SimulationState& st, const Scene& s) {
  InitialState init;
  init.L[0] = init.L[1] = init.L[2] = s.system.L;
  init.strain = st.strain0 + s.flow.rate * st.time;  // the LE offset the positions belong to
  const std::size_t n = st.particles.size();
  init.x.resize(n), init.y.resize(n), init.z.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto t = st.particles.tag[i];
    init.x[t] = st.particles.x[i], init.y[t] = st.particles.y[i], init.z[t] = st.particles.z[i];
  }
  return init;
}

analysis::AnalysisOptions analysis_options(const Scene& s) {
  analysis::AnalysisOptions o;
  o.k = s.analysis.k;
  o.slab_width = s.analysis.slab_width;
  o.criterion = analysis::parse_criterion(s.analysis.criterion);
  o.kcore = s.analysis.kcore;
  return o;
}

// run.target_error: checked every kTargetCheckEvery samples (by sample index, so that a resumed run
// stops where an uninterrupted one does), from strain_min + strain_window on.
constexpr std::size_t kTargetCheckEvery = 20;
bool target_reached(const RunParams& run, const Series& ser) {
  if (!(run.target_error > 0) || ser.by_time || ser.strain.size() % kTargetCheckEvery != 0) return false;
  if (ser.strain.back() < run.strain_min + run.strain_window) return false;
  const MeanEstimate e = analysis::estimate_mean(ser.late(ser.eta_r, run.strain_min));
  return e.converged && e.mean != 0 && e.error <= run.target_error * std::abs(e.mean);
}

void print_estimate(const char* name, const MeanEstimate& e, const char* note = "") {
  if (e.n == 0)  // the summary's first line says why
    std::printf("  %-17s -\n", name);
  else
    std::printf("  %-17s %.5g +- %.2g%s%s\n", name, e.mean, e.error, note, e.converged ? "" : "  (not converged: run longer)");
}

void print_k(const analysis::KSummary& k) {
  std::printf("  k = %d: R %.3g +- %.2g   P %.4g +- %.2g   S %.4g +- %.2g   S_max %.4g +- %.2g\n", k.k, k.R.mean,
              k.R.error, k.P.mean, k.P.error, k.S.mean, k.S.error, k.S_max.mean, k.S_max.error);
  // The caveats of the errors (in /analysis/k<K> too), on screen: "+- 0" from a few snapshots means
  // nothing by itself.
  for (const auto* e : {&k.R, &k.P, &k.S, &k.S_max}) {
    const bool capped = e->method.find("capped") != std::string::npos;
    const bool under = e->method.find("likely underestimated") != std::string::npos;
    const bool unconverged = e->method.find("not converged") != std::string::npos;
    if (capped || under || unconverged) {
      std::printf("          errors: %s%s%s (%lld snapshots): likely underestimated, analyse more snapshots\n",
                  capped ? "block capped at n/5" : "", capped && (under || unconverged) ? ", " : "",
                  unconverged ? "not converged" : under ? "block shorter than tau_int" : "",
                  static_cast<long long>(e->n));
      break;
    }
  }
}

}  // namespace

int run_command(const RunOptions& opt) {
  Scene scene = io::load_scene(opt.scene, opt.sets);
  if (!opt.output.empty()) scene.output.file = opt.output;
  const std::string checkpoint_path = scene.output.file + ".ckpt";
  {  // every file the run writes, before anything runs; never one of the inputs
    const std::string option = opt.output.empty() ? "output.file" : "-o";
    const std::string init = scene.system.init == "pack" ? "" : scene.system.init;
    io::check_output_path(scene.output.file, option);
    io::check_not_an_input(scene.output.file, option, {opt.scene, init, opt.restart});
    if (scene.output.checkpoint_every > 0) {  // its checkpoint, written through a temporary
      const std::string what = fmt::format("{} {}: its checkpoint", option, scene.output.file);
      io::check_output_path(checkpoint_path, what);
      io::check_output_path(checkpoint_path + ".tmp", what);
      io::check_not_an_input(checkpoint_path, what, {opt.scene, init});  // it continues --restart's own
    }
  }
  for (const auto& w : io::scene_warnings(scene)) std::fprintf(stderr, "thicken: warning: %s\n", w.c_str());
  // More threads than cores only wait for each other (280x slower at 64 on 2 cores): clamped.
  const int cores = std::max(1, omp_get_num_procs());
  const int asked = opt.threads > 0 ? opt.threads : omp_get_max_threads();
  if (asked > cores)
    std::fprintf(stderr, "thicken: warning: %d threads asked (%s) on %d cores: running with %d\n", asked,
                 opt.threads > 0 ? "--threads" : "OMP_NUM_THREADS", cores, cores);
  omp_set_num_threads(std::min(asked, cores));
  std::optional<SimulationState> saved;
  std::optional<Scene> its_run;  // the scene the checkpoint was written with
  io::RunProgress progress_at_ckpt;
  if (!opt.restart.empty()) {
    std::string saved_toml;
    saved = io::read_checkpoint(opt.restart, &saved_toml, &progress_at_ckpt);
    its_run = io::load_saved_scene(opt.restart, saved_toml);
    io::check_same_physics(opt.restart, *its_run, scene);
    io::check_checkpoint_run(opt.restart, *saved, *its_run);
  }
  // A restart continues into its own output when that file is still the run's (io/resume.hpp);
  // otherwise it starts a new output at the checkpoint.
  const bool resume = saved && io::output_continues(scene.output.file, progress_at_ckpt);
  if (resume) io::check_same_output_layout(opt.restart, *its_run, scene);
  const InitialState init = saved ? state_positions(*saved, scene) : make_initial_state(scene);
  Simulation sim(scene, init);
  if (saved) sim.restore_state(*saved);
  const Physics& ph = sim.physics();
  const Cadence cad = make_cadence(scene, ph);
  // A checkpoint at the end of the run restarted into a new output would have nothing to average:
  // its output is gone (or was not this run's), and only a rerun can make the averages again.
  if (saved && !resume && sim.steps() >= cad.total)
    throw InputError(fmt::format("{}: --restart: the checkpoint is at the end of the run (step {}), but {} does not "
                                 "hold the run it belongs to (missing, another run's, or cut short by a crash), so "
                                 "there is nothing to compute the averages from: run again without --restart",
                                 opt.restart, sim.steps(), scene.output.file));
  if (saved && !resume)  // said, since the averages then leave out what came before the checkpoint
    std::fprintf(stderr, "thicken: warning: %s does not hold the run of %s (missing, another run's, or damaged): a "
                         "new output starts at the checkpoint (strain %.4g), and its averages hold only the samples "
                         "from there on\n",
                 scene.output.file.c_str(), opt.restart.c_str(), sim.strain());
  const std::array<bool, NTERMS> terms = {ph.contact, ph.friction, ph.lubrication, ph.lubrication_noise, true};
  const analysis::AnalysisOptions aopt = analysis_options(scene);

  // One writer per file: refused if another command holds the output or its checkpoint.
  const io::OutputLock lock(scene.output.file), checkpoint_lock(checkpoint_path);
  // Everything is validated: only now is the output file created (or overwritten, or reopened).
  io::RunOutput out = resume ? io::RunOutput(io::reopen_output(scene.output.file, progress_at_ckpt), scene, terms,
                                             omp_get_max_threads())
                             : io::RunOutput(scene.output.file, scene, terms, omp_get_max_threads());
  const auto output_identity = out.file().identity();  // of the file opened, checked at the end
  std::optional<io::AnalysisOutput> aout;
  std::optional<analysis::AnalysisThread> worker;
  if (cad.analysis) {
    aout.emplace(out.file(), aopt);
    worker.emplace(aopt, static_cast<std::size_t>(scene.analysis.queue));
  }
  std::optional<io::TrajectoryWriter> traj;
  analysis::Snapshot traj_snap;
  std::vector<double> traj_velocity, traj_virial;
  if (cad.trajectory) traj.emplace(out.file(), sim.particles().size(), io::thicken_version());
  std::vector<analysis::SampleResult> analysed;
  if (resume && cad.analysis) analysed = io::read_samples(out.file(), aopt);
  std::int64_t traj_rows = resume ? progress_at_ckpt.trajectory_rows : 0;
  auto collect = [&] {  // results the analysis thread has finished, written on this thread
    if (!worker) return;
    for (auto& r : worker->take_results()) {
      aout->append(r);
      analysed.push_back(std::move(r));
    }
  };

  Progress progress(opt.quiet, scene.run.progress_every);
  const std::size_t n = sim.particles().size();
  if (!opt.quiet)
    std::fprintf(stderr, "thicken run %s -> %s: N %zu, L %.4g, rate %.4g, k %.4g, dt %.4g, %llu steps, %d threads\n",
                 opt.scene.c_str(), scene.output.file.c_str(), n, sim.box().L[0], ph.rate, ph.kn, ph.dt,
                 static_cast<unsigned long long>(cad.total), omp_get_max_threads());

  Series ser;
  ser.by_time = !(ph.rate > 0);
  StressByTerm acc;
  int acc_count = 0;
  double interval_overlap = 0;
  double eta_sum = 0;
  int eta_count = 0;
  if (saved && progress_at_ckpt.present) {  // the sample in progress at the checkpoint
    acc = progress_at_ckpt.acc;
    acc_count = static_cast<int>(progress_at_ckpt.acc_count);
    interval_overlap = progress_at_ckpt.interval_overlap;
  }
  if (resume) {  // the samples before the checkpoint, for the averages
    io::SeriesRows r = io::read_series(out.file());
    ser.strain = std::move(r.strain), ser.time = std::move(r.time), ser.eta_r = std::move(r.eta_r);
    ser.sxz = std::move(r.sxz), ser.n1 = std::move(r.n1), ser.n2 = std::move(r.n2);
    ser.overlap = std::move(r.overlap), ser.contacts = std::move(r.contacts);
    for (std::size_t i = 0; i < ser.strain.size(); ++i)
      if (!ser.by_time && ser.strain[i] > scene.run.strain_min) eta_sum += ser.eta_r[i], ++eta_count;
  }
  const double wall_before = resume ? progress_at_ckpt.wall_s : 0.0;  // the parts of the run before
  // A checkpoint holds everything written so far: the analysis drained, the output flushed first.
  auto checkpoint = [&] {
    if (worker) {
      worker->drain();
      collect();
    }
    out.flush();
    io::RunProgress p;
    p.present = true;
    p.acc = acc;
    p.acc_count = acc_count;
    p.interval_overlap = interval_overlap;
    p.timeseries_rows = static_cast<std::int64_t>(ser.strain.size());
    p.analysis_rows = static_cast<std::int64_t>(analysed.size());
    p.trajectory_rows = traj_rows;
    p.last_strain = ser.strain.empty() ? 0.0 : ser.strain.back();
    p.wall_s = wall_before + progress.elapsed();
    io::write_checkpoint(checkpoint_path, sim.save_state(), io::scene_to_toml(scene), &p);
  };
  std::string status = "completed";
  std::string stopped_on = "strain";  // or "target_error" (run.target_error)
  int code = 0;
  const std::uint64_t start = sim.steps();  // > 0 after a restart
  std::uint64_t done = start;
  try {
    for (std::uint64_t k = sim.steps() + 1; k <= cad.total; ++k) {
      const bool sample = k % cad.sample == 0;
      const bool want = sample || k % cad.stress == 0;
      const bool frame = cad.trajectory && k % cad.trajectory == 0;
      if (frame) sim.request_particle_virials();  // its stress pass stores each pair's virial
      if (frame && !want) {  // a stress pass only for the frame: the sample's stress stays as it was
        StressByTerm unused;
        sim.step(true, &unused);
      } else {
        sim.step(want, &acc);
      }
      done = k;
      acc_count += want;
      interval_overlap = std::max(interval_overlap, sim.last_forces().max_overlap);
      if (cad.analysis && k % cad.analysis == 0) {
        analysis::Snapshot snap = worker->spare();
        fill_snapshot(sim, snap);
        worker->push(std::move(snap));  // waits only if the hand-off is full (counted)
      }
      if (frame) {
        fill_snapshot(sim, traj_snap, false);
        sim.state_in_tag_order(traj_velocity, 1);
        const bool virials = sim.particle_virials(traj_virial);
        traj->append(traj_snap, static_cast<std::int64_t>(k), traj_velocity, virials ? &traj_virial : nullptr);
        ++traj_rows;
      }
      if (sample) {
        io::TimeSample s;
        s.strain = sim.strain();
        s.time = sim.time();
        s.dt = ph.dt;
        s.stress = acc;
        s.stress.scale(1.0 / acc_count);
        const Stress total = s.stress.total();
        s.eta_r = ph.eta_r(total[XZ]);
        s.max_overlap = interval_overlap;
        s.mean_contacts = 2.0 * sim.last_forces().contacts / n;
        out.append(s);
        collect();
        out.flush(1.0);
        ser.strain.push_back(s.strain);
        ser.time.push_back(s.time);
        ser.eta_r.push_back(s.eta_r);
        ser.sxz.push_back(total[XZ]);
        ser.n1.push_back(total[XX] - total[ZZ]);
        ser.n2.push_back(total[ZZ] - total[YY]);
        ser.overlap.push_back(s.max_overlap);
        ser.contacts.push_back(s.mean_contacts);
        if (!ser.by_time && s.strain > scene.run.strain_min) eta_sum += s.eta_r, ++eta_count;
        acc = StressByTerm{};
        acc_count = 0;
        interval_overlap = 0;
        if (target_reached(scene.run, ser)) {
          stopped_on = "target_error";
          if (cad.checkpoint) checkpoint();
          break;
        }
      }
      if (cad.checkpoint && (k % cad.checkpoint == 0 || k == cad.total)) checkpoint();
      if ((k & 255) == 0)
        progress.update(sim.strain(), ph.rate, eta_count ? eta_sum / eta_count : NAN,
                        (k - start) / std::max(progress.elapsed(), 1e-9),
                        double(k - start) / std::max<std::uint64_t>(cad.total - start, 1));
    }
  } catch (const NumericalError& e) {
    status = std::string("numerical failure: ") + e.what();
    code = 3;
  } catch (const IoError& e) {
    // The output's disk is full or gone: nothing more can be written, and what was flushed (about
    // once a second and at each checkpoint) stays. Exit 1: the input was fine.
    if (worker) worker->join();
    std::fprintf(stderr, "thicken: error: %s\n", e.what());
    std::fprintf(stderr, "thicken: the output %s holds what was flushed before the failure (up to %zu samples, "
                 "strain %.4g)%s\n", scene.output.file.c_str(), ser.strain.size(),
                 ser.strain.empty() ? 0.0 : ser.strain.back(),
                 cad.checkpoint ? "; its last checkpoint is whole: free space and run again with --restart" : "");
    return 1;
  }
  progress.finish();
  const double wall_part = progress.elapsed();  // the engine's time: the analysis drain is not counted
  const double psps = double(done - start) * n / std::max(wall_part, 1e-9);
  const double wall = wall_before + wall_part;  // all parts of a resumed run
  if (worker) {
    worker->join();
    collect();
  }
  write_summary(out, ser, scene.run.strain_min, wall, psps, done, status, ph, n, sim.solver_stats(), sim.pairs().builds,
                scene.system.phi);
  out.summary().set_attr("stopped_on", code == 0 ? stopped_on : std::string("failure"));
  out.summary().set_attr("strain_simulated", sim.strain());
  out.summary().set_attr("target_error", scene.run.target_error);
  std::optional<DtCheck> dtc;
  if (scene.run.check_dt && code == 0 && ser.by_time) {
    out.summary().set_attr("check_dt_status", std::string("skipped: eta_r is undefined at rate 0"));
  } else if (scene.run.check_dt && code == 0) {
    if (!opt.quiet) std::fprintf(stderr, "check_dt: rerunning %g strain at dt and dt/2\n", scene.run.check_window);
    try {
      dtc = check_time_step(sim, scene.run.check_window, std::max(1, scene.output.stress_every));
    } catch (const NumericalError& e) {
      out.summary().set_attr("check_dt_status", std::string("numerical failure: ") + e.what());
    }
    if (dtc) {
      auto sum = out.summary();
      sum.set_attr("check_dt_window", dtc->window);
      sum.set_attr("check_dt_eta_r_dt", dtc->eta_dt);
      sum.set_attr("check_dt_eta_r_dt_error", dtc->err_dt);
      sum.set_attr("check_dt_eta_r_half_dt", dtc->eta_half);
      sum.set_attr("check_dt_eta_r_half_dt_error", dtc->err_half);
      sum.set_attr("check_dt_difference", dtc->difference());
    }
  }
  std::optional<analysis::RunSummary> asum;
  if (worker) {
    analysis::SummaryOptions so;
    so.strain_min = scene.run.strain_min;
    so.by_time = ser.by_time;
    so.criterion = aopt.criterion;
    asum = analysis::summarize(analysed, so);
    aout->write_summary(*asum);
    const auto st = worker->stats();
    auto sum = out.summary();
    sum.set_attr("analysis_snapshots", static_cast<std::int64_t>(analysed.size()));  // all parts of the run
    sum.set_attr("analysis_waits", st.waits);
    sum.set_attr("analysis_wait_s", st.wait_seconds);
    sum.set_attr("analysis_work_s", st.work_seconds);
  }
  std::optional<analysis::Spectrum> spec;
  if (ser.sxz.size() >= 16) {  // the sigma_xz spectrum over the averaging window
    std::vector<double> w = ser.late(ser.sxz, scene.run.strain_min);
    const bool whole = w.size() < 16;  // too short after strain_min: the whole series, said so
    if (whole) w = ser.sxz;
    analysis::WelchOptions wo;
    wo.segment = std::min<int>(scene.analysis.welch_segment, static_cast<int>(w.size()));
    spec = analysis::welch(w, 1.0 / (cad.sample * ph.strain_per_step()), wo);  // the actual interval
    io::write_spectrum(out.file(), *spec, "sxz");
    out.file().open_group("spectrum").set_attr("samples", whole ? "all samples (too few after strain_min)"
                                                                   : "samples with strain > strain_min");
  }
  out.flush();
  if (io::file_identity(scene.output.file) != output_identity)
    throw IoError(fmt::format("{}: the output was removed or replaced by another program while the run wrote it: what "
                              "the run wrote is not there{}",
                              scene.output.file,
                              cad.checkpoint ? "; its last checkpoint is whole: run again with --restart" : ""));

  if (code == 3) {
    std::fprintf(stderr, "thicken: %s\n", status.c_str());
    std::fprintf(stderr, "thicken: the output %s holds the %zu samples written before the failure\n",
                 scene.output.file.c_str(), ser.strain.size());
    return code;
  }
  const double smin = scene.run.strain_min;
  const std::size_t used = ser.late(ser.strain, smin).size();
  if (used == 0)
    std::printf("summary: %s  (no sample with %s > run.strain_min = %g: no averages; run longer than strain_min)\n",
                scene.output.file.c_str(), ser.axis(), smin);
  else
    std::printf("summary: %s  (averages over %zu samples with %s > %g)\n", scene.output.file.c_str(), used, ser.axis(),
                smin);
  if (ser.by_time) std::printf("  %-17s %s\n", "eta_r", kEtaRUndefined);
  // at rate 0 the shear stress itself, averaged over time
  const MeanEstimate e = ser.by_time ? estimate(ser, ser.sxz, smin) : estimate(ser, ser.eta_r, smin, true);
  print_estimate(ser.by_time ? "sigma_xz" : "eta_r", e, ser.by_time ? "  (averaged over time)" : "  (solvent 1 not included)");
  if (e.n > 0 && !ser.by_time) {
    const double offset = eta_r_total_offset(ph, scene.system.phi);
    std::printf("  %-17s %.5g +- %.2g  (with the solvent's 1 and Einstein's 2.5 phi = %.3g: as a rheometer)\n",
                "eta_r total", e.mean + offset, e.error, offset - 1);
  }
  if (e.n > 0) std::printf("  %-17s %s\n", "error method", e.method.c_str());
  std::printf("  %-17s %.4g d\n", "max overlap", ser.max_overlap());
  if (const MeanEstimate c = estimate(ser, ser.contacts, smin); c.n > 0)
    std::printf("  %-17s %.4g\n", "contacts/particle", c.mean);
  else
    std::printf("  %-17s -\n", "contacts/particle");
  if (asum) {
    if (asum->n_samples == 0)
      std::printf("  %-17s no analysed snapshot with %s > %g: no cluster averages\n", "clusters", ser.axis(), smin);
    for (const auto& k : asum->kneighbour) print_k(k);
    const auto st = worker->stats();
    std::printf("  %-17s %lld snapshots, %.3g s of analysis, engine waited %lld times (%.3g s)\n", "analysis",
                static_cast<long long>(st.processed), st.work_seconds, static_cast<long long>(st.waits),
                st.wait_seconds);
  }
  if (dtc)
    std::printf("  %-17s eta_r %.5g +- %.2g at dt, %.5g +- %.2g at dt/2 over %g strain: difference %.3g +- %.2g\n",
                "dt check", dtc->eta_dt, dtc->err_dt, dtc->eta_half, dtc->err_half, dtc->window, dtc->difference(),
                std::hypot(dtc->err_dt, dtc->err_half));
  if (const SolverStats sv = sim.solver_stats(); sv.solves > 0) {
    if (ph.direct_solver)
      std::printf("  %-17s %lld sparse LDLT solves\n", "solver", static_cast<long long>(sv.solves));
    else
      std::printf("  %-17s %lld CG solves, %.1f iterations on average (max %d), residual <= %.2g\n", "solver",
                  static_cast<long long>(sv.solves), double(sv.iterations) / double(sv.solves), sv.max_iterations,
                  sv.max_error);
  }
  if (stopped_on == "target_error")
    std::printf("  %-17s relative error of eta_r <= run.target_error = %g at strain %.4g (of %g)\n", "stopped on",
                scene.run.target_error, sim.strain(), scene.run.strain);
  if (done == start && saved) {  // a restart with nothing left: say so rather than 0 particle-steps/s
    std::printf("  %-17s nothing to run: the checkpoint is at step %llu, run.strain = %g needs %llu (raise "
                "run.strain to continue)\n",
                "wall time", static_cast<unsigned long long>(start), scene.run.strain,
                static_cast<unsigned long long>(cad.total));
    return 0;
  }
  std::printf("  %-17s %.3f s  (%llu steps, dt %.4g, %lld pair-list builds)\n", "wall time", wall,
              static_cast<unsigned long long>(done), ph.dt, static_cast<long long>(sim.pairs().builds));
  std::printf("  %-17s %.4g particle-steps/s  (%d threads)\n", "throughput", psps, omp_get_max_threads());
  return 0;
}

}  // namespace thicken::app
