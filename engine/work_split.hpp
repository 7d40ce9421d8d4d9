#pragma once
// Splits a loop's work into one contiguous range per thread, in proportion to each thread's measured
// speed. Threads do not run equally fast: the cores of a VM or of a hybrid laptop CPU differ (here
// 20 %), and the half list gives the first rows the pairs that read other threads' data. Only which
// thread runs a chunk moves, never what a chunk computes, so results stay bitwise the same.
#include <algorithm>
#include <cstdint>
#include <vector>

#include "engine/parallel.hpp"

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

  // Thread t did `work` units in `seconds`: folded into its mean work and mean time with weight
  // kMix; its speed is their ratio. (A mean of the ratios would overrate the thread whose times
  // scatter more, since E[w/T] > w/E[T]: it would get more work and finish last on average.)
  void record(int nthreads, const std::vector<std::int64_t>& work, const std::vector<double>& seconds) {
    if (static_cast<int>(speed_.size()) != nthreads)
      speed_.assign(nthreads, 0.0), work_.assign(nthreads, 0.0), time_.assign(nthreads, 0.0);
    for (int t = 0; t < nthreads; ++t) {
      if (work[t] <= 0 || seconds[t] <= 0) continue;  // nothing measured: keep the estimate
      const bool fresh = time_[t] <= 0;
      work_[t] = fresh ? static_cast<double>(work[t]) : (1 - kMix) * work_[t] + kMix * static_cast<double>(work[t]);
      time_[t] = fresh ? seconds[t] : (1 - kMix) * time_[t] + kMix * seconds[t];
      speed_[t] = work_[t] / time_[t];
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
  std::vector<double> speed_;        // work units per second, per thread
  std::vector<double> work_, time_;  // per thread: mean work units and mean seconds of a call
};

// One parallel loop's chunk ranges, sized by its own measured thread speeds (a loop's cost per row
// is its own: the half list puts more pairs in the first rows). plan() before the region, range()
// and done() inside it, learn() after it.
class LoopSplit {
 public:
  // before(c): the loop's work in chunks [0, c), non-decreasing in c.
  template <class Before>
  void plan(int nthreads, std::int64_t nchunks, Before before) {
    chunks_.first.assign(nthreads + 1, nchunks);
    chunks_.first[0] = 0;
    const std::int64_t total = before(nchunks);
    for (int t = 1; t < nthreads; ++t) {  // the chunk boundary nearest to thread t's start
      const std::int64_t goal = split_.start(t, nthreads, total);
      std::int64_t lo = chunks_.first[t - 1], hi = nchunks;
      while (lo < hi) {  // the first boundary at or past the goal
        const std::int64_t mid = (lo + hi) / 2;
        if (before(mid) < goal)
          lo = mid + 1;
        else
          hi = mid;
      }
      // A chunk is several per cent of a thread's work at small N: always rounding up would hand
      // the earlier thread up to a chunk more, every step.
      if (lo > chunks_.first[t - 1] && goal - before(lo - 1) < before(lo) - goal) --lo;
      chunks_.first[t] = lo;
    }
    work_.assign(nthreads, 0);
    seconds_.assign(nthreads, 0.0);
  }
  // Thread t's chunks when nt threads run (an even split if that is not the planned count).
  std::pair<std::int64_t, std::int64_t> range(int t, int nt, std::int64_t nchunks) const {
    return chunks_.range(t, nt, nchunks);
  }
  // Thread t of nt did `work` units in `seconds` (ignored unless nt is the planned thread count).
  void done(int t, int nt, std::int64_t work, double seconds) {
    if (nt + 1 != static_cast<int>(chunks_.first.size())) return;
    work_[t] = work, seconds_[t] = seconds;
  }
  void learn() {
    const int nthreads = static_cast<int>(work_.size());
    if (nthreads > 1) split_.record(nthreads, work_, seconds_);
  }
  const WorkSplit& speeds() const { return split_; }

 private:
  WorkSplit split_;
  ThreadChunks chunks_;
  std::vector<std::int64_t> work_;
  std::vector<double> seconds_;
};

}  // namespace thicken
