#pragma once
// The in-situ analysis of a run: a snapshot every cadence.analysis steps handed to the analysis
// thread (analysis/analysis_thread.hpp), its results written to /analysis on the run's thread as
// they come, all of them drained before each checkpoint.
#include <vector>

#include "analysis/analysis_thread.hpp"
#include "analysis/run_summary.hpp"
#include "io/analysis_output.hpp"
#include "io/h5.hpp"
#include "run/observer.hpp"
#include "run/snapshot_fill.hpp"

namespace thicken::run {

class AnalysisHandoff : public Observer {
 public:
  // resumed: the output continues a run, whose results so far are read back for the averages.
  AnalysisHandoff(io::h5::File& file, const analysis::AnalysisOptions& options, std::size_t queue, std::uint64_t every,
                  SnapshotFill fill, bool resumed);

  void stepped(const Run& run, std::uint64_t k) override;
  void sampled(const Run&, const io::TimeSample&) override { collect(); }
  void sync(io::RunProgress& p) override;
  void finished() override;

  // Every sample's results, of all parts of the run.
  const std::vector<analysis::SampleResult>& results() const { return results_; }
  // The same once the thread has finished every snapshot handed to it (a stop rule's view).
  const std::vector<analysis::SampleResult>& drained_results();
  analysis::HandoffStats stats() const { return worker_.stats(); }
  // After the run: the clusters' averages over its window (analysis/run_summary.hpp), written to
  // /analysis too.
  analysis::RunSummary summarize(double strain_min, bool by_time);

 private:
  void collect();  // the results the thread has finished, written on this thread

  analysis::Criterion criterion_;
  io::AnalysisOutput out_;
  analysis::AnalysisThread worker_;
  std::uint64_t every_;
  SnapshotFill fill_;
  std::vector<analysis::SampleResult> results_;
};

}  // namespace thicken::run
