#pragma once
// What watches a run (run.hpp) as it goes: the output of its samples, trajectory frames, the
// analysis hand-off, a progress line. Every hook does nothing unless overridden; the run calls its
// observers in the order they were added.
#include <cstdint>

#include "io/checkpoint.hpp"
#include "io/run_output.hpp"

namespace thicken::run {

class Run;

class Observer {
 public:
  virtual ~Observer() = default;
  // Before step k (counted from the run's origin): true if it needs that step's per-particle
  // virials (the step then makes a stress pass for them).
  virtual bool needs_virials(std::uint64_t /*k*/) const { return false; }
  // The engine's state after step k.
  virtual void stepped(const Run& /*run*/, std::uint64_t /*k*/) {}
  // A sample of the time series, closed by the step just made (run.series() takes it after the
  // observers, so that a failed write leaves it out of what the run says it wrote).
  virtual void sampled(const Run& /*run*/, const io::TimeSample& /*s*/) {}
  // Step k is done: its sample, stop rules and checkpoint too.
  virtual void progressed(const Run& /*run*/, std::uint64_t /*k*/) {}
  // Before a checkpoint: everything observed so far written and flushed, its rows counted in p.
  virtual void sync(io::RunProgress& /*p*/) {}
  // The loop has ended (at its end, on a stop rule or a numerical failure, not when the output
  // failed): no work of the observer is left pending.
  virtual void finished() {}
};

}  // namespace thicken::run
