#include "run/analysis_handoff.hpp"

#include "io/resume.hpp"
#include "run/run.hpp"

namespace thicken::run {

AnalysisHandoff::AnalysisHandoff(io::h5::File& file, const analysis::AnalysisOptions& options, std::size_t queue,
                                 std::uint64_t every, SnapshotFill fill, bool resumed)
    : criterion_(options.criterion), out_(file, options), worker_(options, queue), every_(every), fill_(fill) {
  if (resumed) results_ = io::read_samples(file, options);
}

void AnalysisHandoff::stepped(const Run& run, std::uint64_t k) {
  if (k % every_ != 0) return;
  analysis::Snapshot snap = worker_.spare();
  fill_(run.sim(), snap, true);
  worker_.push(std::move(snap));  // waits only if the hand-off is full (counted)
}

void AnalysisHandoff::sync(io::RunProgress& p) {
  worker_.drain();
  collect();
  p.analysis_rows = static_cast<std::int64_t>(results_.size());
}

const std::vector<analysis::SampleResult>& AnalysisHandoff::drained_results() {
  worker_.drain();
  collect();
  return results_;
}

void AnalysisHandoff::finished() {
  worker_.join();
  collect();
}

analysis::RunSummary AnalysisHandoff::summarize(double strain_min, bool by_time) {
  analysis::SummaryOptions so;
  so.strain_min = strain_min;
  so.by_time = by_time;
  so.criterion = criterion_;
  analysis::RunSummary s = analysis::summarize(results_, so);
  out_.write_summary(s);
  return s;
}

void AnalysisHandoff::collect() {
  for (auto& r : worker_.take_results()) {
    out_.append(r);
    results_.push_back(std::move(r));
  }
}

}  // namespace thicken::run
