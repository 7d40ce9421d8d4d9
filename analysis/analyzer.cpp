#include "analysis/analyzer.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "analysis/membership.hpp"

namespace thicken::analysis {

Criterion parse_criterion(std::string_view s) {
  if (s == "slab") return Criterion::slab;
  if (s == "wrap") return Criterion::wrap;
  throw std::invalid_argument("analysis.criterion must be \"slab\" or \"wrap\", not \"" + std::string(s) + "\"");
}

const char* to_string(Criterion c) { return c == Criterion::slab ? "slab" : "wrap"; }

void validate(const AnalysisOptions& o) {
  for (const int k : o.k)
    if (k < 0) throw std::invalid_argument("analysis.k: " + std::to_string(k) + " is negative");
  if (!(o.slab_width > 0.0 && std::isfinite(o.slab_width)))
    throw std::invalid_argument("analysis.slab_width must be > 0 and finite");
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
  analyze_membership(Membership::kneighbour, out.kneighbour);
  out.kcore.clear();
  if (opt_.kcore) analyze_membership(Membership::kcore, out.kcore);
}

void Analyzer::analyze_membership(Membership m, std::vector<KResult>& out) {
  if (m == Membership::kneighbour) {
    level_.resize(graph_.size());
    for (std::size_t i = 0; i < graph_.size(); ++i) level_[i] = graph_.degree(i);
  } else {
    core_numbers(graph_, level_, kcore_work_);
  }
  out.resize(opt_.k.size());
  find_nested_clusters(graph_, level_, opt_.k, nested_, [&](int k, const ClusterSet& cs) {
    for (std::size_t q = 0; q < opt_.k.size(); ++q)
      if (opt_.k[q] == k) {
        out[q].k = k;
        fill_k(cs, out[q]);
      }
  });
}

void Analyzer::fill_k(const ClusterSet& cs, KResult& r) {
  slab_percolation(cs, slabs_, slab_axes_, slab_work_);
  const std::size_t nc = cs.n_clusters();
  r.slab_axes = {false, false, false};
  r.wrap_axes = {false, false, false};
  r.percolating_axes = {false, false, false};
  r.percolating_slab = r.percolating_wrap = false;
  r.wrap_rank = 0;
  perc_.resize(nc);
  for (std::size_t c = 0; c < nc; ++c) {
    const std::uint8_t s = slab_axes_[c], w = cs.wrap_axes[c];
    const std::uint8_t chosen = opt_.criterion == Criterion::slab ? s : w;
    for (int a = 0; a < 3; ++a) {
      r.slab_axes[a] = r.slab_axes[a] || (s >> a & 1);
      r.wrap_axes[a] = r.wrap_axes[a] || (w >> a & 1);
      r.percolating_axes[a] = r.percolating_axes[a] || (chosen >> a & 1);
    }
    r.percolating_slab = r.percolating_slab || s == 7;
    r.percolating_wrap = r.percolating_wrap || w == 7;
    r.wrap_rank = std::max<int>(r.wrap_rank, cs.wrap_rank[c]);
    perc_[c] = chosen == 7 ? 1 : 0;
  }
  cluster_statistics(cs.size, perc_, static_cast<std::int64_t>(graph_.size()), cs.n_members, r, hist_);
}

}  // namespace thicken::analysis
