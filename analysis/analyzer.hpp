#pragma once
// The per-snapshot pipeline of model.md §8: contact graph -> k-particles for each k -> clusters ->
// percolation by slabs and by wrapping -> P, S, S_max, histogram. Holds its scratch buffers so that
// analysing one snapshot after another does not allocate in the loops (one Analyzer per thread).
#include <string_view>
#include <vector>

#include "analysis/cluster_stats.hpp"
#include "analysis/clusters.hpp"
#include "analysis/contact_graph.hpp"
#include "analysis/kcore.hpp"
#include "analysis/membership.hpp"
#include "analysis/results.hpp"
#include "analysis/slab_percolation.hpp"
#include "analysis/snapshot.hpp"

namespace thicken::analysis {

// Mirrors the scene's [analysis] table (conventions.md): k, slab_width, criterion, kcore.
struct AnalysisOptions {
  std::vector<int> k = {2, 3, 4, 5, 6};   // any k >= 0
  double slab_width = 0.45;               // paper: slabs thinner than 0.45 d
  Criterion criterion = Criterion::slab;  // which test defines R_k, P, S (both are always reported)
  bool kcore = false;                     // also the k-core statistics (Sedes et al. 2022)
};

// "slab" or "wrap"; throws std::invalid_argument otherwise.
Criterion parse_criterion(std::string_view s);
const char* to_string(Criterion c);
// Throws std::invalid_argument naming the bad option.
void validate(const AnalysisOptions& o);

class Analyzer {
 public:
  explicit Analyzer(AnalysisOptions options);
  SampleResult analyze(const Snapshot& snap);
  void analyze(const Snapshot& snap, SampleResult& out);
  const AnalysisOptions& options() const { return opt_; }
  const ContactGraph& graph() const { return graph_; }  // of the last snapshot analysed
  // Clusters of the smallest k of the last snapshot (labels index the snapshot's particles).
  const ClusterSet& clusters() const { return nested_.clusters; }

 private:
  void analyze_membership(Membership m, std::vector<KResult>& out);
  void fill_k(const ClusterSet& cs, KResult& r);
  AnalysisOptions opt_;
  ContactGraph graph_;
  CellListWorkspace cells_;
  SlabIndex slabs_;
  SlabWorkspace slab_work_;
  NestedClustersWorkspace nested_;
  KCoreWorkspace kcore_work_;
  std::vector<std::int32_t> level_;
  std::vector<std::uint8_t> slab_axes_, perc_;
  std::vector<std::int64_t> hist_;
};

}  // namespace thicken::analysis
