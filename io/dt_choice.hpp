#pragma once
// The time step integrator.dt_error chose and the evidence for it (run/dt_from_error.hpp,
// docs/numerics.md "Time step from its error"), as one HDF5 group: /dt_choice in the output and
// /checkpoint/dt_choice in a checkpoint, so that a restart goes on at the same step without measuring
// again and its output holds the same evidence.
#include <cstdint>
#include <string>
#include <vector>

#include "io/h5.hpp"

namespace thicken::io {

// One rung of the ladder: dt_auto x factor against dt_auto, over the shadow's segments. A bias is
// the candidate's mean minus the reference's; its error is the standard error over the segments.
struct DtCandidate {
  double factor = 0, dt = 0;
  double eta_r_bias = 0, eta_r_bias_error = 0;
  double contacts_bias = 0, contacts_bias_error = 0;
  bool accepted = false;
  std::string verdict;  // why it was accepted or not
};

struct DtChoice {
  double dt = 0, factor = 1;       // the step the run takes: dt_auto x factor
  double dt_auto = 0;              // integrator.safety's step, the reference
  double dt_stable = 0;            // the stability bound no candidate may exceed (engine/physics.hpp)
  double fraction = 0;             // integrator.dt_error
  double window = 0;               // integrator.dt_window: the strain of the shadow
  std::int64_t segments = 0;       // the window's segments, each a paired measurement
  double eta_r = 0, contacts = 0;  // the reference's means over the window
  // The statistical errors the run's averages are expected to reach, and the biases allowed.
  double eta_r_expected_error = 0, contacts_expected_error = 0;
  double eta_r_tolerance = 0, contacts_tolerance = 0;
  std::vector<DtCandidate> candidates;  // largest first
  std::string status;                   // what was chosen and why
  std::int64_t particle_steps = 0;      // the shadow's cost
  double wall_s = 0;
};

void write_dt_choice(h5::Group g, const DtChoice& c);
// InputError naming the file and group when an attribute is missing or the step is not a finite
// number > 0 (a corrupt checkpoint).
DtChoice read_dt_choice(const h5::Group& g);

}  // namespace thicken::io
