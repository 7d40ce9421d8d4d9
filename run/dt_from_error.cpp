#include "run/dt_from_error.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "analysis/mean_error.hpp"
#include "engine/physics.hpp"
#include "run/dt_shadow.hpp"

namespace thicken::run {

namespace {

constexpr double kLadder[] = {4, 2};  // largest first; dt_auto (x 1) needs no measurement
constexpr double kLeastGain = 1.25;   // a rung the bound brings below this saves too little to measure
// |bias| + t errors within the tolerance: 97.5 % one-sided that the bias is no larger, with Student's t
// for the 9 degrees of freedom of 10 segments.
constexpr double kErrors = 2.262;
static_assert(kShadowSegments == 10, "kErrors is Student's t for 10 segments");

double mean(const std::vector<double>& v) {
  double s = 0;
  for (const double x : v) s += x;
  return s / static_cast<double>(v.size());
}

// The segments' differences are separate pairs of runs, each from its own state: independent.
double standard_error(const std::vector<double>& v) {
  const double m = mean(v);
  double s = 0;
  for (const double x : v) s += (x - m) * (x - m);
  const double n = static_cast<double>(v.size());
  return std::sqrt(s / (n - 1) / n);
}

// The statistical errors the run's averages of eta_r and the contacts will have. Without a target:
// the sheared window's errors of their means (estimate_mean, tau_int within the window) scaled
// from the window to the run's averaging strain; a window shorter than the correlation strain makes
// them low, so the rule strict, never lax. With run.target_error the run stops once eta_r's relative
// error is the target (or ends with a larger one): eta_r's is the target, and the contacts' in
// proportion, as the window relates the two; they follow one network, so that ratio holds where
// either error alone is far from converged.
std::pair<double, double> expected_errors(const analysis::MeanEstimate& eta, const analysis::MeanEstimate& z,
                                          double window, const RunParams& run) {
  const double averaged = run.strain > run.strain_min ? run.strain - run.strain_min : run.strain;
  const double scale = std::sqrt(window / averaged);
  if (!(run.target_error > 0) || !(eta.error > 0)) return {eta.error * scale, z.error * scale};
  const double to_target = run.target_error * std::abs(eta.mean) / eta.error;
  return {eta.error * to_target, z.error * to_target};
}

// "" when |bias| + t errors is within the tolerance, else why not.
std::string outside(const char* name, double bias, double error, double tolerance) {
  const double reach = std::abs(bias) + kErrors * error;
  if (reach <= tolerance) return "";
  return fmt::format("{}: |bias| + {} errors = {:.3g} > tolerance {:.3g}", name, kErrors, reach, tolerance);
}

io::DtCandidate judge(const ShadowCandidate& s, const io::DtChoice& c) {
  io::DtCandidate d;
  d.dt = s.dt;
  d.factor = s.dt / c.dt_auto;
  if (!s.failure.empty()) {
    d.verdict = "numerical failure: " + s.failure;
    return d;
  }
  d.eta_r_bias = mean(s.difference.eta_r), d.eta_r_bias_error = standard_error(s.difference.eta_r);
  d.contacts_bias = mean(s.difference.contacts), d.contacts_bias_error = standard_error(s.difference.contacts);
  std::string why = outside("eta_r", d.eta_r_bias, d.eta_r_bias_error, c.eta_r_tolerance);
  const std::string z = outside("contacts", d.contacts_bias, d.contacts_bias_error, c.contacts_tolerance);
  if (!z.empty()) why += (why.empty() ? "" : "; ") + z;
  d.accepted = why.empty();
  d.verdict = d.accepted ? "within tolerance" : why;
  return d;
}

}  // namespace

io::DtChoice choose_time_step(const Scene& scene, const InitialState& start) {
  io::DtChoice c;
  const Physics ph = make_physics(scene);
  c.dt = c.dt_auto = ph.dt;
  c.dt_stable = stable_time_step(ph);
  c.fraction = scene.integrator.dt_error;
  c.window = scene.integrator.dt_window;
  c.segments = kShadowSegments;
  // Each rung at most the stability bound; a rung the bound brings down to another's is that one.
  std::vector<double> ladder;
  for (const double f : kLadder)
    if (const double dt = std::min(f * c.dt_auto, c.dt_stable);
        dt >= kLeastGain * c.dt_auto && (ladder.empty() || dt < ladder.back()))
      ladder.push_back(dt);
  if (ladder.empty()) {
    c.status = fmt::format("dt_auto: the stability bound {:.4g} is less than {} dt_auto, nothing to measure",
                           c.dt_stable, kLeastGain);
    return c;
  }
  const Shadow sh = run_shadow(scene, start, c.dt_auto, ladder, c.window, scene.integrator.dt_settle);
  c.particle_steps = static_cast<std::int64_t>(sh.particle_steps);
  c.wall_s = sh.wall_s;
  if (!sh.failure.empty()) {
    c.status = "dt_auto: the shadow failed: " + sh.failure;
    return c;
  }
  const analysis::MeanEstimate eta = analysis::estimate_mean(sh.sheared.eta_r);
  const analysis::MeanEstimate z = analysis::estimate_mean(sh.sheared.contacts);
  c.eta_r = eta.mean, c.contacts = z.mean;
  const double window = sh.sample_strain * double(sh.sheared.eta_r.size());
  std::tie(c.eta_r_expected_error, c.contacts_expected_error) = expected_errors(eta, z, window, scene.run);
  c.eta_r_tolerance = c.fraction * c.eta_r_expected_error;
  c.contacts_tolerance = c.fraction * c.contacts_expected_error;
  for (const ShadowCandidate& s : sh.candidates) c.candidates.push_back(judge(s, c));
  // The largest rung accepted with every smaller one: a bias that is not monotone in dt is not trusted.
  for (auto d = c.candidates.rbegin(); d != c.candidates.rend() && d->accepted; ++d) c.dt = d->dt;
  for (io::DtCandidate& d : c.candidates)
    if (d.accepted && d.dt > c.dt) d.accepted = false, d.verdict = "within tolerance, but a smaller rung is not";
  c.factor = c.dt / c.dt_auto;
  c.status = c.dt > c.dt_auto ? fmt::format("dt_auto x {:.3g}: the largest rung within tolerance", c.factor)
                              : "dt_auto: no rung within tolerance";
  return c;
}

}  // namespace thicken::run
