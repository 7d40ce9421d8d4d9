#include "run/cadence.hpp"

#include <algorithm>

namespace thicken::run {

Cadence make_cadence(const Scene& s, const Physics& ph) {
  Cadence c;
  c.total = ph.steps_of(s.run.strain);
  c.sample = ph.steps_between(s.output.sample_every);
  c.stress = std::max(1, s.output.stress_every);
  if (s.output.trajectory_every > 0) c.trajectory = ph.steps_between(s.output.trajectory_every);
  if (s.output.checkpoint_every > 0) c.checkpoint = ph.steps_between(s.output.checkpoint_every);
  if (s.analysis.enabled) c.analysis = ph.steps_between(s.analysis.sample_every);
  return c;
}

}  // namespace thicken::run
