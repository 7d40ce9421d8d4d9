#include "io/analysis_output.hpp"

#include <fmt/format.h>

#include "io/summary_estimate.hpp"

namespace thicken::io {

AnalysisOutput::AnalysisOutput(h5::File& file, const analysis::AnalysisOptions& options)
    : root_(file.group("analysis")) {
  root_.set_attr("criterion", analysis::to_string(options.criterion));
  root_.set_attr("slab_width", options.slab_width);
  root_.set_attr("definition",
                 "k-neighbour particles: degree >= k in the full contact graph (r_ij < d, LE "
                 "minimum image); clusters: contacts between two k-neighbour particles (model.md 8)");
  strain_ = root_.dataset<double>("strain");
  time_ = root_.dataset<double>("time");
  contacts_ = root_.dataset<std::int64_t>("n_contacts");
  mean_degree_ = root_.dataset<double>("mean_degree");
  samples_ = static_cast<std::int64_t>(strain_.rows());  // > 0 when a run resumes into its file
  for (int k : options.k) kn_.push_back(make_group(fmt::format("k{}", k)));
  if (options.kcore)
    for (int k : options.k) kc_.push_back(make_group(fmt::format("kcore{}", k)));
}

AnalysisOutput::KGroup AnalysisOutput::make_group(const std::string& name) {
  KGroup g;
  g.group = root_.group(name);
  g.percolating = g.group.dataset<std::uint8_t>("percolating");
  g.axes = g.group.dataset<std::uint8_t>("percolating_axes", 3);
  g.axes.set_attr("components", "x y z");
  g.slab = g.group.dataset<std::uint8_t>("percolating_slab");
  g.wrap = g.group.dataset<std::uint8_t>("percolating_wrap");
  g.n_k = g.group.dataset<std::int64_t>("n_kparticles");
  g.n_clusters = g.group.dataset<std::int64_t>("n_clusters");
  g.P = g.group.dataset<double>("P");
  g.P_k = g.group.dataset<double>("P_k");
  g.S = g.group.dataset<double>("S");
  g.S_max = g.group.dataset<double>("S_max");
  g.largest = g.group.dataset<std::int64_t>("largest");
  g.sizes = g.group.dataset<std::int64_t>("cluster_sizes", 3);
  g.sizes.set_attr("components", "sample size count");
  g.sizes.set_attr("layout",
                   "one row per (sample, cluster size) with count > 0; sample indexes the rows of "
                   "the other datasets");
  return g;
}

void AnalysisOutput::append_k(KGroup& g, const analysis::KResult& r, std::int64_t sample) {
  g.percolating.append<std::uint8_t>({static_cast<std::uint8_t>(r.percolating)});
  g.axes.append<std::uint8_t>({static_cast<std::uint8_t>(r.percolating_axes[0]),
                               static_cast<std::uint8_t>(r.percolating_axes[1]),
                               static_cast<std::uint8_t>(r.percolating_axes[2])});
  g.slab.append<std::uint8_t>({static_cast<std::uint8_t>(r.percolating_slab)});
  g.wrap.append<std::uint8_t>({static_cast<std::uint8_t>(r.percolating_wrap)});
  g.n_k.append<std::int64_t>({r.n_kparticles});
  g.n_clusters.append<std::int64_t>({r.n_clusters});
  g.P.append(r.P);
  g.P_k.append(r.P_k);
  g.S.append(r.S);
  g.S_max.append(static_cast<double>(r.S_max));
  g.largest.append<std::int64_t>({r.largest});
  std::vector<std::int64_t> rows;
  rows.reserve(3 * r.cluster_sizes.size());
  for (const auto& sc : r.cluster_sizes) rows.insert(rows.end(), {sample, sc.size, sc.count});
  if (!rows.empty()) g.sizes.append(rows);
}

void AnalysisOutput::append(const analysis::SampleResult& r) {
  strain_.append(r.strain);
  time_.append(r.time);
  contacts_.append<std::int64_t>({r.n_contacts});
  mean_degree_.append(r.mean_degree);
  for (std::size_t i = 0; i < kn_.size() && i < r.kneighbour.size(); ++i) append_k(kn_[i], r.kneighbour[i], samples_);
  for (std::size_t i = 0; i < kc_.size() && i < r.kcore.size(); ++i) append_k(kc_[i], r.kcore[i], samples_);
  ++samples_;
}

namespace {
void put_k(h5::Group& g, const analysis::KSummary& s) {
  s.for_each_estimate([&](const char* name, const analysis::Estimate& e) { write_estimate(g, name, e); });
}
// A group without samples to average still gets every attribute (readers index them by name):
// counts of 0, means and errors of 0, and the method saying why.
void put_no_samples(h5::Group& g) {
  analysis::KSummary().for_each_estimate([&](const char* name, const analysis::Estimate&) {
    analysis::Estimate e;
    e.method = "no samples after strain_min: no average";
    write_estimate(g, name, e);
  });
}
}  // namespace

void AnalysisOutput::write_summary(const analysis::RunSummary& s) {
  root_.set_attr("strain_min", s.strain_min);
  root_.set_attr("summary_samples", s.n_samples);
  root_.set_attr("summary_status", s.n_samples > 0 ? std::string("ok")
                                                   : std::string("no analysed snapshot after strain_min: no averages"));
  auto write = [&](std::vector<KGroup>& groups, const std::vector<analysis::KSummary>& sums) {
    for (std::size_t i = 0; i < groups.size(); ++i) {
      if (i < sums.size() && s.n_samples > 0)
        put_k(groups[i].group, sums[i]);
      else
        put_no_samples(groups[i].group);
    }
  };
  write(kn_, s.kneighbour);
  write(kc_, s.kcore);
}

void write_spectrum(h5::File& file, const analysis::Spectrum& s, const std::string& series) {
  auto g = file.group("spectrum");
  auto f = g.create_dataset<double>("frequency");
  f.append(s.frequency);
  f.set_attr("unit", "per unit strain");
  auto p = g.create_dataset<double>("psd_" + series);
  p.append(s.psd);
  p.set_attr("normalisation", "one-sided density: sum_k psd_k * df = variance of the series (Parseval)");
  g.set_attr("method", "Welch");
  g.set_attr("window", s.window);
  g.set_attr("detrend", s.detrend);
  g.set_attr("scaling", s.scaling);
  g.set_attr("segment", s.segment);
  g.set_attr("overlap", s.overlap);
  g.set_attr("n_segments", s.n_segments);
  g.set_attr("fs", s.fs);
  g.set_attr("fftw_plan", "FFTW_ESTIMATE");
}

}  // namespace thicken::io
