#include "analysis/analyzer.hpp"

#include <stdexcept>
#include <string>

#include "analysis/membership.hpp"

namespace thicken::analysis {

Criterion parse_criterion(std::string_view s) {
  if (s == "slab") return Criterion::slab;
  if (s == "wrap") return Criterion::wrap;
  throw std::invalid_argument("analysis.criterion must be \"slab\" or \"wrap\", not \"" +
                              std::string(s) + "\"");
}

const char* to_string(Criterion c) { return c == Criterion::slab ? "slab" : "wrap"; }

void validate(const AnalysisOptions& o) {
  for (const int k : o.k)
    if (k < 0) throw std::invalid_argument("analysis.k: " + std::to_string(k) + " is negative");
  if (!(o.slab_width > 0.0))
    throw std::invalid_argument("analysis.slab_width must be > 0");
}

Analyzer::Analyzer(AnalysisOptions options) : opt_(std::move(options)) { validate(opt_); }

SampleResult Analyzer::analyze(const Snapshot& snap) {
  SampleResult r;
  analyze(snap, r);
  return r;
}

void Analyzer::analyze(const Snapshot& snap, SampleResult& out) {
  build_contact_graph(snap, graph_, cells_);
  build_slab_index(graph_, opt_.slab_width, slabs_);
  out.strain = snap.strain;
  out.time = snap.time;
  out.n_particles = static_cast<std::int64_t>(graph_.size());
  out.n_contacts = static_cast<std::int64_t>(graph_.n_contacts());
  out.mean_degree = graph_.size() ? 2.0 * double(out.n_contacts) / double(graph_.size()) : 0.0;
  out.kneighbour.resize(opt_.k.size());
  for (std::size_t q = 0; q < opt_.k.size(); ++q)
    analyze_k(opt_.k[q], Membership::kneighbour, out.kneighbour[q]);
  out.kcore.clear();
  if (opt_.kcore) {
    core_numbers(graph_, core_, kcore_work_);
    out.kcore.resize(opt_.k.size());
    for (std::size_t q = 0; q < opt_.k.size(); ++q)
      analyze_k(opt_.k[q], Membership::kcore, out.kcore[q]);
  }
}

void Analyzer::analyze_k(int k, Membership m, KResult& r) {
  if (m == Membership::kneighbour)
    kneighbour_mask(graph_, k, mask_);
  else
    kcore_mask(core_, k, mask_);
  find_clusters(graph_, mask_, clusters_, uf_);
  slab_percolation(clusters_, slabs_, slab_axes_, slab_work_);

  const std::size_t nc = clusters_.n_clusters();
  r.k = k;
  r.slab_axes = {false, false, false};
  r.wrap_axes = {false, false, false};
  r.percolating_axes = {false, false, false};
  r.percolating_slab = r.percolating_wrap = false;
  r.wrap_rank = 0;
  perc_.resize(nc);
  for (std::size_t c = 0; c < nc; ++c) {
    const std::uint8_t s = slab_axes_[c], w = clusters_.wrap_axes[c];
    const std::uint8_t chosen = opt_.criterion == Criterion::slab ? s : w;
    for (int a = 0; a < 3; ++a) {
      r.slab_axes[a] = r.slab_axes[a] || (s >> a & 1);
      r.wrap_axes[a] = r.wrap_axes[a] || (w >> a & 1);
      r.percolating_axes[a] = r.percolating_axes[a] || (chosen >> a & 1);
    }
    r.percolating_slab = r.percolating_slab || s == 7;
    r.percolating_wrap = r.percolating_wrap || w == 7;
    r.wrap_rank = std::max<int>(r.wrap_rank, clusters_.wrap_rank[c]);
    perc_[c] = chosen == 7 ? 1 : 0;
  }
  cluster_statistics(clusters_.size, perc_, static_cast<std::int64_t>(graph_.size()),
                     clusters_.n_members, r, hist_);
}

}  // namespace thicken::analysis
