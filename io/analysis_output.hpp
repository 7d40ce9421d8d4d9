#pragma once
// Writes analysis results under /analysis/k<K>/ (and /analysis/kcore<K>/), the run summary of the
// clusters and the stress spectrum under /spectrum (conventions.md). The same layout for in-situ
// results of `thicken run` and for `thicken analyze`; rows are appended as samples arrive.
#include <vector>

#include "analysis/analyzer.hpp"
#include "analysis/results.hpp"
#include "analysis/welch.hpp"
#include "io/h5.hpp"

namespace thicken::io {

class AnalysisOutput {
 public:
  AnalysisOutput(h5::File& file, const analysis::AnalysisOptions& options);
  void append(const analysis::SampleResult& r);
  // Attributes on each k group and /analysis: R, P, P_k, S, S_max with errors and methods. Every
  // group gets them, with counts of 0 when no sample was past strain_min (never a nan).
  void write_summary(const analysis::RunSummary& s);

 private:
  struct KGroup {
    h5::Group group;
    h5::Dataset percolating, axes, slab, wrap, n_k, n_clusters, P, P_k, S, S_max, largest, sizes;
  };
  KGroup make_group(const std::string& name);
  void append_k(KGroup& g, const analysis::KResult& r, std::int64_t sample);

  h5::Group root_;
  h5::Dataset strain_, time_, contacts_, mean_degree_;
  std::vector<KGroup> kn_, kc_;
  std::int64_t samples_ = 0;
};

void write_spectrum(h5::File& file, const analysis::Spectrum& s, const std::string& series);

}  // namespace thicken::io
