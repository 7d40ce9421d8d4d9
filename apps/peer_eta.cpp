#include "apps/peer_eta.hpp"

#include <fmt/format.h>

#include <cmath>

#include "engine/errors.hpp"
#include "engine/physics.hpp"
#include "io/lammps_log.hpp"
#include "io/summary_estimate.hpp"

namespace thicken::app {

namespace {

// The options that made the window, as given.
std::string window_flags(const analysis::StrainWindow& w) {
  std::string s;
  if (std::isfinite(w.lo)) s = fmt::format("--strain-min {:g}", w.lo);
  if (std::isfinite(w.hi)) s += fmt::format("{}--strain-max {:g}", s.empty() ? "" : " ", w.hi);
  return s;
}

}  // namespace

PeerEta peer_eta(const std::string& log, double rate, double eta0, const analysis::StrainWindow& window) {
  const io::StressLog s = io::read_stress_log(log);
  PeerEta p;
  p.log = log, p.rate = rate, p.eta0 = eta0, p.step = s.step, p.time = s.time;
  for (std::size_t i = 0; i < s.step.size(); ++i) {
    p.strain.push_back(rate * s.time[i]);
    p.eta_r.push_back(s.sxz[i] / (eta0 * rate));
  }
  // --eta0 or --rate so small that sxz / (eta0 rate) overflows: no summary holds an inf
  for (const double e : p.eta_r)
    if (!std::isfinite(e))
      throw InputError(
          fmt::format("{}: --eta0 {:g} and --rate {:g} give eta_r = sxz / (eta0 rate) = {}, not a finite "
                      "number",
                      log, eta0, rate, e));
  p.mean = analysis::estimate_window(p.strain, p.eta_r, window);
  if (p.mean.n == 0)
    throw InputError(fmt::format("{}: {} keeps no row of the log: its {} rows have strain {:g} to {:g}", log,
                                 window_flags(window), p.strain.size(), p.strain.front(), p.strain.back()));
  return p;
}

void check_time_step(const PeerEta& p, double dt) {
  // LAMMPS prints Time with 8 significant digits: agreement to 1e-6 is agreement.
  for (std::size_t i = 0; i < p.step.size(); ++i)
    if (std::abs(p.time[i] - double(p.step[i]) * dt) > 1e-6 * std::abs(p.time[i]) + 1e-12)
      throw InputError(
          fmt::format("{}: step {} is at time {:.8g}, but --dt {:g} puts it at {:.8g}: the log's time step "
                      "is not the dump's (another run, or the wrong --dt)",
                      p.log, p.step[i], p.time[i], dt, double(p.step[i]) * dt));
}

void write_peer_eta(io::h5::File& out, const PeerEta& p) {
  auto ts = out.group("timeseries");
  ts.set_attr("source", p.log);
  ts.create_dataset<double>("strain").append(p.strain);
  ts.create_dataset<double>("time").append(p.time);
  auto eta = ts.create_dataset<double>("eta_r");
  eta.append(p.eta_r);
  eta.set_attr("definition",
               fmt::format("{} (the LAMMPS log's v_sxz, eta0 {:g}, rate {:g})", kEtaRDefinition, p.eta0, p.rate));
  auto sum = out.group("summary");
  io::write_summary_estimate(sum, "eta_r", p.mean);
  sum.set_attr("eta_r_definition", kEtaRDefinition);
  sum.set_attr("stress_log", p.log);
  sum.set_attr("eta0", p.eta0);
  sum.set_attr("rate", p.rate);
}

}  // namespace thicken::app
