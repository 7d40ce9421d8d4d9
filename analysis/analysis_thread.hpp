#pragma once
// The in-situ analysis thread (issue 3): snapshots handed over by the engine through a bounded
// hand-off (handoff.hpp) and analysed by one Analyzer on a std::thread, results kept per sample.
//
//   AnalysisThread at(options, /*capacity=*/scene.analysis.queue);
//   ... every sample_every strain:
//       Snapshot s = at.spare();  // a recycled snapshot whose vectors keep their capacity
//       fill s (positions, box, le_offset, strain, time, contacts if the engine has them);
//       at.push(std::move(s));    // blocks only when `capacity` snapshots wait
//   at.join();                    // drains; rethrows an analysis error
//   auto samples = at.take_results();  auto st = at.stats();  // st.waits, st.wait_seconds
#include <vector>

#include "analysis/analyzer.hpp"
#include "analysis/handoff.hpp"

namespace thicken::analysis {

class AnalysisThread {
 public:
  AnalysisThread(AnalysisOptions options, std::size_t capacity);
  void push(Snapshot snap) { h_.push(std::move(snap)); }
  Snapshot spare();  // empty Snapshot if none is left over
  void join() { h_.join(); }
  void drain() { h_.drain(); }  // every pushed snapshot analysed (before a checkpoint)
  std::vector<SampleResult> take_results() { return h_.take_results(); }
  HandoffStats stats() const { return h_.stats(); }

 private:
  Analyzer analyzer_;  // used only by the worker thread
  Handoff<Snapshot, SampleResult> h_;
};

}  // namespace thicken::analysis
