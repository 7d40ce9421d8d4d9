#include "apps/run_report.hpp"

#include <fmt/format.h>
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "io/dt_choice.hpp"
#include "run/averages.hpp"

namespace thicken::app {

namespace {
// The targets of run.target_* that a run asked, as the scene writes them.
std::string targets_asked(const RunParams& r) {
  std::string s;
  auto add = [&](const char* key, double v) {
    if (v > 0) s += fmt::format("{}run.{} = {:g}", s.empty() ? "" : ", ", key, v);
  };
  add("target_error", r.target_error);
  add("target_R_error", r.target_R_error);
  add("target_P_error", r.target_P_error);
  add("target_S_error", r.target_S_error);
  if (r.target_R_error > 0 || r.target_P_error > 0 || r.target_S_error > 0) s += fmt::format(" at k = {}", r.target_k);
  return s;
}
}  // namespace

namespace {

using analysis::MeanEstimate;

void print_estimate(const char* name, const MeanEstimate& e, const char* note = "") {
  if (e.n == 0)  // the summary's first line says why
    std::printf("  %-17s -\n", name);
  else
    std::printf("  %-17s %.5g +- %.2g%s%s\n", name, e.mean, e.error, note,
                e.converged ? "" : "  (not converged: run longer)");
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
                  unconverged ? "not converged"
                  : under     ? "block shorter than tau_int"
                              : "",
                  static_cast<long long>(e->n));
      break;
    }
  }
}

// The averages of the time series: eta_r (sigma_xz at rate 0), max overlap, contacts.
void print_series(const run::SceneRun& r) {
  const run::Series& ser = r.series();
  const Scene& scene = r.scene();
  const double smin = scene.run.strain_min;
  const std::size_t used = ser.late(ser.strain).size();
  if (used == 0)
    std::printf("summary: %s  (no sample with %s > run.strain_min = %g: no averages; run longer than strain_min)\n",
                scene.output.file.c_str(), ser.axis(), smin);
  else
    std::printf("summary: %s  (averages over %zu samples with %s > %g)\n", scene.output.file.c_str(), used, ser.axis(),
                smin);
  const bool eta_r = ser.eta_r_defined();
  if (!eta_r) std::printf("  %-17s %s\n", "eta_r", ser.by_time() ? run::kEtaRUndefined : run::kEtaRWithoutSolvent);
  // at rate 0 (or without a solvent) the shear stress itself
  const MeanEstimate e = eta_r ? run::estimate(ser, ser.eta_r, true) : run::estimate(ser, ser.sxz);
  print_estimate(eta_r ? "eta_r" : "sigma_xz", e,
                 eta_r           ? "  (solvent 1 not included)"
                 : ser.by_time() ? "  (averaged over time)"
                                 : "");
  if (e.n > 0 && eta_r) {
    const double offset = run::eta_r_total_offset(r.sim().physics(), scene.system.phi);
    std::printf("  %-17s %.5g +- %.2g  (with the solvent's 1 and Einstein's 2.5 phi = %.3g: as a rheometer)\n",
                "eta_r total", e.mean + offset, e.error, offset - 1);
  }
  if (e.n > 0) std::printf("  %-17s %s\n", "error method", e.method.c_str());
  if (const Physics& ph = r.sim().physics(); ph.stress_controlled()) {
    const run::ControlledFlow c = run::controlled_flow(ser, ph);
    print_estimate("rate", c.rate, "  (the response to flow.stress)");
    print_estimate("sigma_xz", run::estimate(ser, ser.sxz), fmt::format("  (imposed {:g})", ph.stress_target).c_str());
    if (c.rate.n > 0)
      std::printf("  %-17s %.5g +- %.2g  (flow.stress / (eta0 <rate>))\n", "eta_r from rate", c.eta_r, c.eta_r_error);
  }
  std::printf("  %-17s %.4g d\n", "max overlap", ser.max_overlap());
  if (const MeanEstimate c = run::estimate(ser, ser.contacts); c.n > 0)
    std::printf("  %-17s %.4g\n", "contacts/particle", c.mean);
  else
    std::printf("  %-17s -\n", "contacts/particle");
}

// integrator.dt_error: the step taken and each rung's evidence (/dt_choice).
void print_dt_choice(const io::DtChoice& c) {
  std::printf("  %-17s %s: dt %.4g (dt_auto %.4g, shadow %.3g s)\n", "dt from error", c.status.c_str(), c.dt, c.dt_auto,
              c.wall_s);
  for (const io::DtCandidate& d : c.candidates)
    std::printf("  %-17s x %g: eta_r %+.3g +- %.2g (tolerance %.3g), contacts %+.3g +- %.2g (tolerance %.3g): %s\n", "",
                d.factor, d.eta_r_bias, d.eta_r_bias_error, c.eta_r_tolerance, d.contacts_bias, d.contacts_bias_error,
                c.contacts_tolerance, d.verdict.c_str());
}

}  // namespace

int report_run(const run::SceneRun& r) {
  const Scene& scene = r.scene();
  const run::Series& ser = r.series();
  const Simulation& sim = r.sim();
  const Physics& ph = sim.physics();
  if (r.run().ending() == run::Ending::numerical_failure) {
    std::fprintf(stderr, "thicken: %s\n", r.status().c_str());
    std::fprintf(stderr, "thicken: the output %s holds the %zu samples written before the failure\n",
                 scene.output.file.c_str(), ser.size());
    return 3;
  }
  print_series(r);
  if (const auto& asum = r.clusters()) {
    if (asum->n_samples == 0)
      std::printf("  %-17s no analysed snapshot with %s > %g: no cluster averages\n", "clusters", ser.axis(),
                  scene.run.strain_min);
    for (const auto& k : asum->kneighbour) print_k(k);
    const auto st = *r.analysis_stats();
    std::printf("  %-17s %lld snapshots, %.3g s of analysis, engine waited %lld times (%.3g s)\n", "analysis",
                static_cast<long long>(st.processed), st.work_seconds, static_cast<long long>(st.waits),
                st.wait_seconds);
  }
  if (const auto& dtc = r.dt_check())
    std::printf("  %-17s eta_r %.5g +- %.2g at dt, %.5g +- %.2g at dt/2 over %g strain: difference %.3g +- %.2g\n",
                "dt check", dtc->eta_dt, dtc->err_dt, dtc->eta_half, dtc->err_half, dtc->window, dtc->difference(),
                std::hypot(dtc->err_dt, dtc->err_half));
  if (const auto& c = r.dt_choice()) print_dt_choice(*c);
  if (const SolverStats sv = sim.solver_stats(); sv.solves > 0) {
    if (ph.direct_solver)
      std::printf("  %-17s %lld sparse LDLT solves\n", "solver", static_cast<long long>(sv.solves));
    else
      std::printf("  %-17s %lld CG solves, %.1f iterations on average (max %d), residual <= %.2g\n", "solver",
                  static_cast<long long>(sv.solves), double(sv.iterations) / double(sv.solves), sv.max_iterations,
                  sv.max_error);
  }
  if (r.run().stopped_on() == "target_error")
    std::printf("  %-17s every target met (%s) at strain %.4g (of %g)\n", "stopped on",
                targets_asked(scene.run).c_str(), sim.strain(), scene.run.strain);
  const std::uint64_t start = r.run().first_step(), done = r.run().last_step();
  if (done == start && r.restarted()) {  // a restart with nothing left: say so rather than 0 particle-steps/s
    std::printf(
        "  %-17s nothing to run: the checkpoint is at step %llu, run.strain = %g needs %llu (raise "
        "run.strain to continue)\n",
        "wall time", static_cast<unsigned long long>(start), scene.run.strain,
        static_cast<unsigned long long>(r.run().cadence().total));
    return 0;
  }
  std::printf("  %-17s %.3f s  (%llu steps, dt %.4g, %lld pair-list builds)\n", "wall time", r.wall_s(),
              static_cast<unsigned long long>(done), ph.dt, static_cast<long long>(sim.pairs().builds));
  std::printf("  %-17s %.4g particle-steps/s  (%d threads)\n", "throughput", r.particle_steps_per_s(),
              omp_get_max_threads());
  return 0;
}

}  // namespace thicken::app
