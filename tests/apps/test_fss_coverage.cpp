// Coverage of thicken fss's errors (analysis/fss_study.hpp): 200 synthetic studies drawn like the
// paper's study, scenes/paper/rigidity-percolation.toml (its sizes, its rate grid, its seeds and its
// snapshots past strain_min, 600 a run), from a known scaling function with rate_c 5.2 and nu 0.8
// (the laptop sweep's nu, docs/science.md). The 68 % intervals must contain the true rate_c and nu in
// 60-76 % of the studies (the binomial sd of a coverage of 68 % over 200 studies is 3.3 %), with the
// table's binomial resampling and with blocks of the snapshot series alike.
//
// A run: its contact network's mean degree an AR(1) series with tau_int 5 snapshots (the laptop
// sweep's runs at rate 5, the slowest near the jump), R_4 = 1 where it exceeds the quantile that makes
// R = f((rate - rate_c) L^(1/nu)) on average; R_4, its n_eff and its block length from
// analysis::summarize, as thicken run makes them. f is the logistic (1 + tanh) / 2, rising from 0.1 to
// 0.9 over 1.5 rate units at the smallest size (the laptop sweep's N = 1688: 0.11 at rate 5, 0.985 at
// 8); at the largest it rises within one step of the grid, so that most points are 0 or 1
// throughout. (The collapse interpolates logit R, straight for this f: with a Gaussian f instead
// nu's intervals held it in 77 %, docs/science.md.) Cost: 200 studies x 101 fits x 2 resamplings, about 30 s in Release
// on one core (100 replicas a study: the 16th and 84th percentiles to about 0.15 of the error).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <random>

#include "analysis/fss_study.hpp"
#include "analysis/run_summary.hpp"
#include "io/sweep_file.hpp"

namespace thicken {
namespace {

using namespace analysis;

constexpr double kRateC = 5.2, kNu = 0.8, kTauDegree = 5.0;
constexpr int kStudies = 200, kReplicas = 100;

// The paper's study: a (L, rate) per point (repeated for seeds), and its snapshots per run.
struct Design {
  std::vector<std::pair<double, double>> runs;
  std::size_t snapshots = 0;
  double smallest_L = 0;
};

Design paper_design() {
  const auto spec = io::read_sweep(std::string(THICKEN_SOURCE_DIR) + "/scenes/paper/rigidity-percolation.toml");
  Design d;
  d.smallest_L = INFINITY;
  for (const auto& p : io::expand_sweep(spec)) {
    const Scene& s = p.scene;
    const double L = s.system.L > 0 ? s.system.L : std::cbrt(double(s.system.N) * M_PI / 6.0 / s.system.phi);
    d.runs.emplace_back(L, s.flow.rate);
    d.smallest_L = std::min(d.smallest_L, L);
    d.snapshots = static_cast<std::size_t>(std::floor((s.run.strain - s.run.strain_min) / s.analysis.sample_every));
  }
  return d;
}

double normal_cdf(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }

// z with P(Z > z) = p for a standard normal Z (bisection: the tails need no more).
double exceeded_with(double p) {
  double lo = -40, hi = 40;
  for (int i = 0; i < 200; ++i) (1.0 - normal_cdf(0.5 * (lo + hi)) > p ? lo : hi) = 0.5 * (lo + hi);
  return 0.5 * (lo + hi);
}

// One run of the study at (L, rate): its R_4 and n_eff as thicken run's summary gives them, and its
// series for the block bootstrap.
FssRunAt draw_run(double L, double rate, const Design& d, std::mt19937_64& rng) {
  const double width = 0.75 * std::pow(d.smallest_L, 1 / kNu);  // f from 0.1 to 0.9 over 1.5 rates at L_min
  const double x = (rate - kRateC) * std::pow(L, 1 / kNu) / width;
  const double threshold = exceeded_with(0.5 * (1 + std::tanh(std::atanh(0.8) * x)));  // f(+-1) = 0.9, 0.1
  const double a = (2 * kTauDegree - 1) / (2 * kTauDegree + 1);                        // AR(1) with tau_int kTauDegree
  std::normal_distribution<double> g;
  std::vector<SampleResult> samples(d.snapshots);
  double z = g(rng);
  for (std::size_t i = 0; i < d.snapshots; ++i) {
    z = a * z + std::sqrt(1 - a * a) * g(rng);
    SampleResult& s = samples[i];
    s.strain = double(i), s.mean_degree = z;
    s.kneighbour.resize(1);
    s.kneighbour[0].k = 4, s.kneighbour[0].percolating = z > threshold;
  }
  SummaryOptions so;
  so.strain_min = -1, so.resamples = 2;  // R's mean, n_eff and block are all fss needs
  const KSummary k = summarize(samples, so).kneighbour[0];
  FssRunAt r{L, rate, {}};
  r.run.mean = {k.R.mean, 0, 0, 0};
  r.run.n_eff = k.R.n_eff;
  r.run.block = k.R.block;
  for (const SampleResult& s : samples)
    for (auto& v : r.run.series) v.push_back(s.kneighbour[0].percolating ? 1.0 : 0.0);
  return r;
}

struct Coverage {
  int rate_c = 0, nu = 0, failed = 0;
  std::vector<double> rate_c_values, nu_values;
  double rate_c_error = 0, nu_error = 0;  // mean over the studies
};

void add(Coverage& c, const FssStudy& st) {
  c.rate_c += st.rate_c.lo <= kRateC && kRateC <= st.rate_c.hi;
  c.nu += st.nu.lo <= kNu && kNu <= st.nu.hi;
  c.failed += st.failed;
  c.rate_c_values.push_back(st.rate_c.value), c.nu_values.push_back(st.nu.value);
  c.rate_c_error += st.rate_c.error() / kStudies, c.nu_error += st.nu.error() / kStudies;
}

double sd(const std::vector<double>& v) {
  double m = 0, s2 = 0;
  for (const double x : v) m += x / double(v.size());
  for (const double x : v) s2 += (x - m) * (x - m) / double(v.size() - 1);
  return std::sqrt(s2);
}

void report(const char* how, const Coverage& c) {
  std::printf(
      "%s: rate_c in its 68 %% interval in %.1f %% of %d studies, nu in %.1f %%; errors (mean) %.4f and %.4f "
      "against the studies' spread %.4f and %.4f; %d of %d replicas failed\n",
      how, 100.0 * c.rate_c / kStudies, kStudies, 100.0 * c.nu / kStudies, c.rate_c_error, c.nu_error,
      sd(c.rate_c_values), sd(c.nu_values), c.failed, kStudies * kReplicas);
}

TEST(FssCoverage, IntervalsOfSixtyEightPercentHoldOnStudiesLikeThePapers) {
  const auto t0 = std::chrono::steady_clock::now();
  const Design d = paper_design();
  ASSERT_GE(d.runs.size(), 30u);
  ASSERT_GE(d.snapshots, 100u);
  Coverage table, blocks;
  for (int s = 0; s < kStudies; ++s) {
    std::mt19937_64 rng(1000 + s);
    std::vector<FssRunAt> runs;
    for (const auto& [L, rate] : d.runs) runs.push_back(draw_run(L, rate, d, rng));
    FssStudyOptions o;
    o.replicas = kReplicas, o.seed = 7 + s, o.ratios = false, o.spreads = false;
    add(blocks, study_fss(group_points(runs), o));
    for (auto& r : runs) r.run.series = {};  // the table's means only
    add(table, study_fss(group_points(runs), o));
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("%zu runs a study, %zu snapshots a run, %.1f s\n", d.runs.size(), d.snapshots, seconds);
  report("table (binomial R)", table);
  report("blocks of the series", blocks);
  for (const Coverage* c : {&table, &blocks}) {
    EXPECT_GE(c->rate_c, 0.60 * kStudies);
    EXPECT_LE(c->rate_c, 0.76 * kStudies);
    EXPECT_GE(c->nu, 0.60 * kStudies);
    EXPECT_LE(c->nu, 0.76 * kStudies);
    EXPECT_LT(c->failed, kStudies * kReplicas / 100);  // replicas whose collapse fails are rare
  }
}

}  // namespace
}  // namespace thicken
