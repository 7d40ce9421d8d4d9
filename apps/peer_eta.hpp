#pragma once
// `thicken analyze DUMP --stress-log LOG`: the LAMMPS peer's relative viscosity from its thermo log
// (io/lammps_log.hpp), eta_r = sxz / (eta0 rate) at strain = rate * time, averaged over strain >
// strain_min with the estimator of thicken run (analysis/mean_error.hpp), and written where thicken
// run keeps its own: /timeseries/{strain,time,eta_r} and the eta_r attributes of /summary.
#include <string>
#include <vector>

#include "analysis/mean_error.hpp"
#include "io/h5.hpp"

namespace thicken::app {

struct PeerEta {
  std::string log;
  double rate = 0, eta0 = 1, strain_min = 0;
  std::vector<double> strain, time, eta_r;  // every row of the log
  analysis::MeanEstimate mean;              // over strain > strain_min
};

// Reads and checks the log: its Time column must be Step * dt (the dump's strain is rate * timestep
// * dt, so another dt would put the two engines' strains apart), and strain_min (every row when not
// given) must keep a row. InputError naming the log otherwise.
PeerEta peer_eta(const std::string& log, double rate, double dt, double eta0, double strain_min, bool strain_min_given);

// /timeseries and the eta_r attributes of /summary (with stress_log, eta0, rate).
void write_peer_eta(io::h5::File& out, const PeerEta& p);

}  // namespace thicken::app
