#include "apps/peer_eta.hpp"

#include <fmt/format.h>

#include <cmath>

#include "engine/errors.hpp"
#include "engine/physics.hpp"
#include "io/lammps_log.hpp"
#include "io/summary_estimate.hpp"

namespace thicken::app {

PeerEta peer_eta(const std::string& log, double rate, double dt, double eta0, double strain_min,
                 bool strain_min_given) {
  const io::StressLog s = io::read_stress_log(log);
  PeerEta p;
  p.log = log, p.rate = rate, p.eta0 = eta0;
  // LAMMPS prints Time with 8 significant digits: agreement to 1e-6 is agreement.
  for (std::size_t i = 0; i < s.step.size(); ++i)
    if (std::abs(s.time[i] - double(s.step[i]) * dt) > 1e-6 * std::abs(s.time[i]) + 1e-12)
      throw InputError(
          fmt::format("{}: step {} is at time {:.8g}, but --dt {:g} puts it at {:.8g}: the log's time step "
                      "is not the dump's (another run, or the wrong --dt)",
                      log, s.step[i], s.time[i], dt, double(s.step[i]) * dt));
  std::vector<double> late;
  for (std::size_t i = 0; i < s.step.size(); ++i) {
    p.strain.push_back(rate * s.time[i]);
    p.time.push_back(s.time[i]);
    p.eta_r.push_back(s.sxz[i] / (eta0 * rate));
  }
  p.strain_min = strain_min_given ? strain_min : std::nextafter(p.strain.front(), -INFINITY);  // every row
  for (std::size_t i = 0; i < p.strain.size(); ++i)
    if (p.strain[i] > p.strain_min) late.push_back(p.eta_r[i]);
  if (late.empty())
    throw InputError(fmt::format("{}: --strain-min {:g} keeps no row of the log: its {} rows have strain {:g} to {:g}",
                                 log, strain_min, p.strain.size(), p.strain.front(), p.strain.back()));
  // --eta0 or --rate so small that sxz / (eta0 rate) overflows: no summary holds an inf
  for (const double e : p.eta_r)
    if (!std::isfinite(e))
      throw InputError(
          fmt::format("{}: --eta0 {:g} and --rate {:g} give eta_r = sxz / (eta0 rate) = {}, not a finite "
                      "number",
                      log, eta0, rate, e));
  p.mean = analysis::estimate_mean(late);
  return p;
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
