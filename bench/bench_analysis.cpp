// Analysis of one snapshot at the paper's largest size (N = 45563, L = 34.92, phi = 0.56) for
// k = 2..6 on one core; goal < 20 ms (issue 3). The configuration: random positions relaxed by a
// few hundred overdamped steps of soft repulsion, which leaves a liquid-like packing whose
// contact numbers (r < d) are in the range the sheared suspension shows (printed as counters:
// mean degree, N_k and R_k). Particles are numbered in cell order, as a sorting engine has them.
//   build-analysis/bench/bench_analysis --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "analysis/analyzer.hpp"
#include "analysis/contact_graph.hpp"
#include "analysis/welch.hpp"

namespace {

using namespace thicken::analysis;

// Overdamped soft repulsion F = (sigma - r) n between pairs closer than sigma, step dt.
Snapshot relaxed_configuration(std::size_t n, double L, double sigma, int steps, double dt) {
  Snapshot s;
  s.L[0] = s.L[1] = s.L[2] = L;
  std::mt19937_64 rng(56);
  std::uniform_real_distribution<double> u(0.0, L);
  for (std::size_t i = 0; i < n; ++i) {
    s.x.push_back(u(rng));
    s.y.push_back(u(rng));
    s.z.push_back(u(rng));
  }
  s.radius.assign(n, 0.5 * sigma);
  ContactGraph g;
  CellListWorkspace w;
  std::vector<double> fx(n), fy(n), fz(n);
  for (int t = 0; t < steps; ++t) {
    build_contact_graph(s, g, w);
    std::fill(fx.begin(), fx.end(), 0.0);
    std::fill(fy.begin(), fy.end(), 0.0);
    std::fill(fz.begin(), fz.end(), 0.0);
    for (std::size_t i = 0; i < n; ++i) {
      for (std::int64_t e = g.offset[i]; e < g.offset[i + 1]; ++e) {
        const std::int32_t j = g.neighbour[e];
        const Shift sh = g.shift[e];
        const double dx = g.x[j] + sh.a * L - g.x[i], dy = g.y[j] + sh.b * L - g.y[i], dz = g.z[j] + sh.c * L - g.z[i];
        const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
        const double f = r > 0 ? (sigma - r) / r : 0.0;  // pushes i away from j
        fx[i] -= f * dx;
        fy[i] -= f * dy;
        fz[i] -= f * dz;
      }
    }
    for (std::size_t i = 0; i < n; ++i) {
      s.x[i] = g.x[i] + dt * fx[i];
      s.y[i] = g.y[i] + dt * fy[i];
      s.z[i] = g.z[i] + dt * fz[i];
      box_of(s).wrap_position(s.x[i], s.y[i], s.z[i]);
    }
  }
  s.radius.clear();  // contacts at d = 1
  s.le_offset = 0.3 * L;
  return s;
}

// The same particles numbered in cell order, as an engine that sorts its particles hands them.
Snapshot sorted_by_cell(const Snapshot& s) {
  std::vector<std::size_t> idx(s.size());
  for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = i;
  auto key = [&](std::size_t i) { return (int(s.z[i]) * 64 + int(s.y[i])) * 64 + int(s.x[i]); };
  std::sort(idx.begin(), idx.end(), [&](auto a, auto b) { return key(a) < key(b); });
  Snapshot t = s;
  for (std::size_t i = 0; i < idx.size(); ++i) {
    t.x[i] = s.x[idx[i]];
    t.y[i] = s.y[idx[i]];
    t.z[i] = s.z[idx[i]];
  }
  return t;
}

// Two states of the same packing: relaxed at diameter 1 (mean degree 4.6, even 6-neighbour
// clusters percolate: the heaviest graph) and at diameter 1.0018 (mean degree 2.1, 4-neighbour
// clusters percolate and 5-neighbour ones do not: near the paper's threshold).
const Snapshot& paper_snapshot(int which = 0) {
  static const Snapshot dense = sorted_by_cell(relaxed_configuration(45563, 34.92, 1.0, 300, 0.2));
  static const Snapshot threshold = sorted_by_cell(relaxed_configuration(45563, 34.92, 1.0018, 300, 0.2));
  return which == 0 ? dense : threshold;
}

void report(benchmark::State& state, const SampleResult& r) {
  state.counters["mean_degree"] = r.mean_degree;
  for (const KResult& k : r.kneighbour) {
    // (std::string appends rather than "literal" + string: GCC 12 warns falsely on the latter)
    std::string nk = "Nk", rk = "R";
    nk += std::to_string(k.k);
    rk += std::to_string(k.k);
    state.counters[nk] = double(k.n_kparticles);
    state.counters[rk] = k.percolating;
  }
}

// The whole per-snapshot analysis, contact search included: what the analysis thread does.
void BM_AnalyzeSnapshot(benchmark::State& state) {
  const Snapshot& s = paper_snapshot(static_cast<int>(state.range(0)));
  AnalysisOptions o;
  o.k = {2, 3, 4, 5, 6};
  o.kcore = state.range(1) != 0;
  Analyzer an(o);
  SampleResult r;
  for (auto _ : state) {
    an.analyze(s, r);
    benchmark::DoNotOptimize(r);
  }
  report(state, r);
}
BENCHMARK(BM_AnalyzeSnapshot)
    ->ArgsProduct({{0, 1}, {0, 1}})
    ->ArgNames({"state", "kcore"})
    ->Unit(benchmark::kMillisecond);

// The same with the engine's contact list handed over (no search).
void BM_AnalyzeSnapshotGivenContacts(benchmark::State& state) {
  Snapshot s = paper_snapshot(static_cast<int>(state.range(0)));
  const ContactGraph g = build_contact_graph(s);
  for (std::size_t i = 0; i < g.size(); ++i)
    for (const auto j : g.row(i))
      if (static_cast<std::size_t>(j) > i) s.contacts.push_back({std::int32_t(i), j});
  Analyzer an(AnalysisOptions{});
  SampleResult r;
  for (auto _ : state) {
    an.analyze(s, r);
    benchmark::DoNotOptimize(r);
  }
  report(state, r);
}
BENCHMARK(BM_AnalyzeSnapshotGivenContacts)->Arg(0)->Arg(1)->ArgName("state")->Unit(benchmark::kMillisecond);

void BM_ContactGraph(benchmark::State& state) {
  const Snapshot& s = paper_snapshot(static_cast<int>(state.range(0)));
  ContactGraph g;
  CellListWorkspace w;
  for (auto _ : state) {
    build_contact_graph(s, g, w);
    benchmark::DoNotOptimize(g.neighbour.data());
  }
  state.counters["contacts"] = double(g.n_contacts());
}
BENCHMARK(BM_ContactGraph)->Arg(0)->Arg(1)->ArgName("state")->Unit(benchmark::kMillisecond);

// Welch spectrum of a long stress series (40 strain units at 1000 samples per strain).
void BM_Welch(benchmark::State& state) {
  std::mt19937_64 rng(1);
  std::normal_distribution<double> g;
  std::vector<double> x(40000);
  for (auto& v : x) v = g(rng);
  WelchOptions o;
  o.segment = static_cast<int>(state.range(0));
  for (auto _ : state) {
    Spectrum sp = welch(x, 1000.0, o);
    benchmark::DoNotOptimize(sp.psd.data());
  }
}
BENCHMARK(BM_Welch)->Arg(256)->Arg(4096)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
