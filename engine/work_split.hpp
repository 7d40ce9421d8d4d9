#pragma once
// Splits a loop's work into one contiguous range per thread, in proportion to each thread's measured
// speed. Threads do not run equally fast: the cores of a VM or of a hybrid laptop CPU differ (here
// 20 %), and the half list gives the first rows the pairs that read other threads' data. Only which
// thread runs a chunk moves, never what a chunk computes, so results stay bitwise the same.
#include <cstdint>
#include <vector>

namespace thicken {

class WorkSplit {
 public:
  // Start of thread t's share of [0, total) work units, for nthreads threads (t = nthreads gives total).
  std::int64_t start(int t, int nthreads, std::int64_t total) const {
    if (t <= 0) return 0;
    if (t >= nthreads) return total;
    if (static_cast<int>(speed_.size()) != nthreads) return total * t / nthreads;
    double before = 0, all = 0;
    for (int u = 0; u < nthreads; ++u) (u < t ? before : all) += speed_[u];
    all += before;
    return static_cast<std::int64_t>(static_cast<double>(total) * (before / all));
  }

  // Thread t did `work` units in `seconds`: folded into its speed with weight kMix.
  void record(int nthreads, const std::vector<std::int64_t>& work, const std::vector<double>& seconds) {
    if (static_cast<int>(speed_.size()) != nthreads) speed_.assign(nthreads, 0.0);
    for (int t = 0; t < nthreads; ++t) {
      if (work[t] <= 0 || seconds[t] <= 0) continue;  // nothing measured: keep the estimate
      const double s = static_cast<double>(work[t]) / seconds[t];
      speed_[t] = speed_[t] > 0 ? (1 - kMix) * speed_[t] + kMix * s : s;
    }
    for (int t = 0; t < nthreads; ++t)  // a thread never measured gets the mean of the others
      if (speed_[t] <= 0) speed_[t] = mean_positive();
  }

  const std::vector<double>& speeds() const { return speed_; }

 private:
  static constexpr double kMix = 0.2;  // smooths out a step disturbed by the OS
  double mean_positive() const {
    double s = 0;
    int k = 0;
    for (double v : speed_)
      if (v > 0) s += v, ++k;
    return k ? s / k : 1.0;
  }
  std::vector<double> speed_;  // work units per second, per thread
};

}  // namespace thicken
