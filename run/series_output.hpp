#pragma once
// The time series into the run's output: each sample appended to /timeseries, the file flushed
// about once a second (a killed run keeps what came before) and before each checkpoint.
#include "io/run_output.hpp"
#include "run/observer.hpp"

namespace thicken::run {

class SeriesOutput : public Observer {
 public:
  explicit SeriesOutput(io::RunOutput& out) : out_(out) {}
  void sampled(const Run&, const io::TimeSample& s) override {
    out_.append(s);
    out_.flush(1.0);
  }
  void sync(io::RunProgress&) override { out_.flush(); }

 private:
  io::RunOutput& out_;
};

}  // namespace thicken::run
