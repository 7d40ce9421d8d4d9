#pragma once
// The sample in progress of a run's time series: the stress summed over its steps, and the largest
// overlap since the last sample. A checkpoint holds it, so that a restart's first sample is exact.
#include <cstddef>

#include "engine/simulation.hpp"
#include "io/checkpoint.hpp"
#include "io/run_output.hpp"

namespace thicken::run {

class StressSample {
 public:
  // Where the steps' stress goes: the step adds to it.
  StressByTerm* sums() { return &acc_; }
  // After each step; wanted: the step added its stress.
  void stepped(const Simulation& sim, bool wanted);
  // The sample the steps since the last one make, and a fresh one begun.
  io::TimeSample close(const Simulation& sim);

  void save(io::RunProgress& p) const;
  void restore(const io::RunProgress& p);

 private:
  StressByTerm acc_;
  int count_ = 0;
  double max_overlap_ = 0;
};

}  // namespace thicken::run
