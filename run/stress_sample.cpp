#include "run/stress_sample.hpp"

#include <algorithm>

namespace thicken::run {

void StressSample::stepped(const Simulation& sim, bool wanted) {
  count_ += wanted;
  max_overlap_ = std::max(max_overlap_, sim.last_forces().max_overlap);
}

io::TimeSample StressSample::close(const Simulation& sim) {
  const Physics& ph = sim.physics();
  io::TimeSample s;
  s.strain = sim.strain();
  s.time = sim.time();
  s.dt = ph.dt;
  s.rate = ph.rate;
  s.stress = acc_;
  s.stress.scale(1.0 / count_);
  s.eta_r = ph.eta_r(s.stress.total()[XZ]);
  s.max_overlap = max_overlap_;
  s.mean_contacts = 2.0 * sim.last_forces().contacts / sim.particles().size();
  acc_ = StressByTerm{};
  count_ = 0;
  max_overlap_ = 0;
  return s;
}

void StressSample::save(io::RunProgress& p) const {
  p.present = true;
  p.acc = acc_;
  p.acc_count = count_;
  p.interval_overlap = max_overlap_;
}

void StressSample::restore(const io::RunProgress& p) {
  acc_ = p.acc;
  count_ = static_cast<int>(p.acc_count);
  max_overlap_ = p.interval_overlap;
}

}  // namespace thicken::run
