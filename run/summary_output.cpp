#include "run/summary_output.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "analysis/welch.hpp"
#include "io/analysis_output.hpp"
#include "io/summary_estimate.hpp"
#include "run/averages.hpp"

namespace thicken::run {

void write_series_summary(io::RunOutput& out, const Series& ser, const Simulation& sim, double phi, const RunCost& cost,
                          const std::string& status) {
  const Physics& ph = sim.physics();
  auto sum = out.summary();
  auto put = [&](const std::string& name, const std::vector<double>& v, bool is_eta_r = false) {
    io::write_summary_estimate(sum, name, estimate(ser, v, is_eta_r));
  };
  put("eta_r", ser.eta_r, true);
  // The whole relative viscosity a rheometer sees: the solvent's 1 and, unless the validation
  // switch already put it in eta_r, Einstein's one-body 2.5 phi, which model.md's drag lacks.
  if (const analysis::MeanEstimate e = estimate(ser, ser.eta_r, true); e.n > 0) {
    const double offset = eta_r_total_offset(ph, phi);
    sum.set_attr("eta_r_total_mean", e.mean + offset);
    sum.set_attr("eta_r_total_error", e.error);
    sum.set_attr("eta_r_total_definition", fmt::format("eta_r + 1 (solvent) + {:.4g} (Einstein's 2.5 phi{})",
                                                       offset - 1, ph.one_body_stresslet ? ", already in eta_r" : ""));
  }
  put("sigma_xz", ser.sxz);
  put("N1", ser.n1);
  put("N2", ser.n2);
  put("mean_contacts", ser.contacts);
  if (ph.stress_controlled()) {  // the rate is the response: its mean, and the viscosity it gives
    const ControlledFlow c = controlled_flow(ser, ph);
    io::write_summary_estimate(sum, "rate", c.rate);
    sum.set_attr("stress_target", ph.stress_target);
    sum.set_attr("eta_r_from_rate_mean", c.eta_r);
    sum.set_attr("eta_r_from_rate_error", c.eta_r_error);
    sum.set_attr("eta_r_from_rate_definition", "flow.stress / (eta0 <rate>), error from the rate's");
  }
  sum.set_attr("max_overlap", ser.max_overlap());
  sum.set_attr("strain_min", ser.strain_min());
  sum.set_attr("averages_over", fmt::format("samples with {} > strain_min", ser.axis()));
  sum.set_attr("wall_s", cost.wall_s);
  sum.set_attr("particle_steps_per_s", cost.particle_steps_per_s);
  sum.set_attr("steps", static_cast<std::int64_t>(cost.steps));
  sum.set_attr("list_builds", sim.pairs().builds);  // how often the skin was used up (cost, docs/numerics.md)
  sum.set_attr("N", static_cast<std::int64_t>(sim.particles().size()));
  sum.set_attr("dt", ph.dt);
  sum.set_attr("status", status);
  sum.set_attr("eta_r_definition", kEtaRDefinition);
  if (const SolverStats solver = sim.solver_stats(); solver.solves > 0) {  // implicit and overdamped: the sparse solves
    sum.set_attr("solver_solves", solver.solves);
    sum.set_attr("solver_iterations_mean", double(solver.iterations) / double(solver.solves));
    sum.set_attr("solver_iterations_max", static_cast<std::int64_t>(solver.max_iterations));
    sum.set_attr("solver_residual_max", solver.max_error);
  }
}

void write_dt_check(io::RunOutput& out, const DtCheck& c) {
  auto sum = out.summary();
  sum.set_attr("check_dt_window", c.window);
  sum.set_attr("check_dt_eta_r_dt", c.eta_dt);
  sum.set_attr("check_dt_eta_r_dt_error", c.err_dt);
  sum.set_attr("check_dt_eta_r_half_dt", c.eta_half);
  sum.set_attr("check_dt_eta_r_half_dt_error", c.err_half);
  sum.set_attr("check_dt_difference", c.difference());
}

void write_sxz_spectrum(io::RunOutput& out, const Series& ser, int welch_segment, double interval) {
  if (ser.sxz.size() < 16) return;
  std::vector<double> w = ser.late(ser.sxz);
  const bool whole = w.size() < 16;  // too short after strain_min: the whole series, said so
  if (whole) w = ser.sxz;
  analysis::WelchOptions wo;
  wo.segment = std::min<int>(welch_segment, static_cast<int>(w.size()));
  io::write_spectrum(out.file(), analysis::welch(w, 1.0 / interval, wo), "sxz");
  out.file()
      .open_group("spectrum")
      .set_attr("samples", whole ? "all samples (too few after strain_min)" : "samples with strain > strain_min");
}

}  // namespace thicken::run
