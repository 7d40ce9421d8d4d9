#pragma once
// The run's time series as its averages see it: one value of each figure per sample, and the
// averaging window, the samples past run.strain_min (a time without shear).
#include <cstdint>
#include <vector>

#include "io/resume.hpp"
#include "io/run_output.hpp"

namespace thicken::run {

class Series : public io::SeriesRows {
 public:
  // by_time: strain_min is a time (no shear, or stress control); eta_r_defined: eta_r =
  // sigma_xz / (eta0 rate) has a value (a rate, the imposed or the response, and a solvent).
  Series(bool by_time, double strain_min, bool eta_r_defined)
      : by_time_(by_time), eta_r_defined_(eta_r_defined), strain_min_(strain_min) {}

  void add(const io::TimeSample& s);
  // The samples before a checkpoint, read back from the output the run continues (io/resume.hpp).
  void resume(io::SeriesRows rows);

  // The values of v (one per sample) in the averaging window.
  std::vector<double> late(const std::vector<double>& v) const;
  std::size_t size() const { return strain.size(); }
  double last_strain() const { return strain.empty() ? 0.0 : strain.back(); }
  double max_overlap() const;
  // The running mean of eta_r over the window for the progress line: NaN before its first sample
  // and without shear.
  double running_eta_r() const;

  bool by_time() const { return by_time_; }  // rate 0 or stress control: strain_min is a time
  bool eta_r_defined() const { return eta_r_defined_; }
  double strain_min() const { return strain_min_; }
  const char* axis() const { return by_time_ ? "time" : "strain"; }

 private:
  void count_in_window(double strain, double eta_r);

  bool by_time_, eta_r_defined_;
  double strain_min_;
  double eta_sum_ = 0;
  std::int64_t eta_count_ = 0;
};

}  // namespace thicken::run
