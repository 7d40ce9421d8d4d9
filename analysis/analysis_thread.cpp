#include "analysis/analysis_thread.hpp"

namespace thicken::analysis {

AnalysisThread::AnalysisThread(AnalysisOptions options, std::size_t capacity)
    : analyzer_(std::move(options)), h_(capacity, [this](Snapshot& s) { return analyzer_.analyze(s); }) {}

Snapshot AnalysisThread::spare() {
  if (auto s = h_.take_spare()) {
    Snapshot& t = *s;
    t.x.clear();
    t.y.clear();
    t.z.clear();
    t.radius.clear();
    t.contacts.clear();
    return std::move(t);
  }
  return Snapshot{};
}

}  // namespace thicken::analysis
