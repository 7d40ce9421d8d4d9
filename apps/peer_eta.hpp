#pragma once
// The LAMMPS peer's relative viscosity from its thermo log (io/lammps_log.hpp), eta_r = sxz / (eta0
// rate) at strain = rate * time, averaged over a strain window with the estimator of thicken run
// (analysis/window_mean.hpp): `thicken summary --stress-log LOG` prints it, `thicken analyze DUMP
// --stress-log LOG` writes it where thicken run keeps its own, /timeseries/{strain,time,eta_r} and
// the eta_r attributes of /summary.
#include <cstdint>
#include <string>
#include <vector>

#include "analysis/window_mean.hpp"
#include "io/h5.hpp"

namespace thicken::app {

struct PeerEta {
  std::string log;
  double rate = 0, eta0 = 1;
  std::vector<std::int64_t> step;
  std::vector<double> strain, time, eta_r;  // every row of the log
  analysis::MeanEstimate mean;              // over the window
};

// Reads the log and averages its rows in `window` (--strain-min, --strain-max; infinite ends where
// not given); InputError naming the log and the options when the window keeps no row.
PeerEta peer_eta(const std::string& log, double rate, double eta0, const analysis::StrainWindow& window);

// The log's Time column must be Step * dt: a dump's strain is rate * timestep * dt, so another dt
// would put the two engines' strains apart. InputError naming the log otherwise.
void check_time_step(const PeerEta& p, double dt);

// /timeseries and the eta_r attributes of /summary (with stress_log, eta0, rate).
void write_peer_eta(io::h5::File& out, const PeerEta& p);

}  // namespace thicken::app
