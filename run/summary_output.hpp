#pragma once
// What the end of a run writes besides the analysis: /summary with every average of the time
// series (mean, error, method), the run's cost and the time-step check, and the sigma_xz spectrum.
#include <cstdint>
#include <string>

#include "engine/simulation.hpp"
#include "io/run_output.hpp"
#include "run/check_dt.hpp"
#include "run/series.hpp"

namespace thicken::run {

struct RunCost {
  double wall_s = 0;                // all parts of a resumed run
  double particle_steps_per_s = 0;  // of this part
  std::uint64_t steps = 0;          // the last step made
};

// The averages (0 and a reason, never a nan), max_overlap, the cost, status and the solver's work.
void write_series_summary(io::RunOutput& out, const Series& ser, const Simulation& sim, double phi, const RunCost& cost,
                          const std::string& status);
void write_dt_check(io::RunOutput& out, const DtCheck& c);
// The spectrum of sigma_xz over the window (the whole series when fewer than 16 samples are in
// it, said so), samples `interval` apart; nothing below 16 samples in all.
void write_sxz_spectrum(io::RunOutput& out, const Series& ser, int welch_segment, double interval);

}  // namespace thicken::run
