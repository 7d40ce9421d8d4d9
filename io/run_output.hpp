#pragma once
// The HDF5 file of one run (conventions.md "Output file"): /parameters, /timeseries, /summary.
// Time series grow sample by sample and are flushed as the run goes, so a killed run leaves a
// readable file with everything written so far.
#include <array>
#include <chrono>
#include <string>
#include <vector>

#include "engine/params.hpp"
#include "engine/stress.hpp"
#include "io/h5.hpp"

namespace thicken::io {

struct TimeSample {
  double strain = 0, time = 0, dt = 0;
  StressByTerm stress;  // averaged over the sample interval
  double eta_r = 0;
  double max_overlap = 0;    // largest overlap over the interval (in d)
  double mean_contacts = 0;  // contacts per particle at the sample
  double rate = 0;           // the shear rate over the interval (stress control: the response)
};

class RunOutput {
 public:
  // Creates (truncates) the file. `terms` says which stress terms the scene computes: only those get
  // a stress_<term> dataset. Writes the resolved scene and provenance into /parameters.
  RunOutput(const std::string& path, const Scene& scene, const std::array<bool, NTERMS>& terms, int threads);
  // The same on a file already open: a run resumed from its checkpoint (io/resume.hpp) keeps its
  // rows and appends to them.
  RunOutput(h5::File file, const Scene& scene, const std::array<bool, NTERMS>& terms, int threads);

  void append(const TimeSample& s);
  // Flushes when at least `min_interval` seconds passed since the last flush (or always if 0).
  void flush(double min_interval = 0.0);
  h5::File& file() { return file_; }
  h5::Group summary();

 private:
  h5::File file_;
  std::array<bool, NTERMS> terms_;
  h5::Dataset strain_, time_, dt_, stress_, eta_r_, max_overlap_, mean_contacts_;
  bool has_rate_ = false;  // stress control: the rate, the response, is a series of its own
  h5::Dataset rate_;
  std::array<h5::Dataset, NTERMS> term_;
  std::chrono::steady_clock::time_point last_flush_;
};

}  // namespace thicken::io
