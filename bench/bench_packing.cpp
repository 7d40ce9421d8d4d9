// Initial-packing generator (engine/packing.cpp): wall time at the paper's sizes.
//   bench_packing                                      N = 13500 and 1e5 at phi = 0.56
//   bench_packing --packing_n=1000000 [--packing_phi=0.60] [--packing_seed=1]
//                                                      adds one extra run (1e6 takes tens of s)
// Counters: FIRE iterations, neighbour-list builds, min centre distance of the result.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "engine/packing.hpp"

namespace {

void run_packing(benchmark::State& state, std::int64_t n, double phi, std::uint64_t seed) {
  const double L = thicken::packing_box_length(n, phi);
  thicken::PackingReport report;
  for (auto _ : state) {
    thicken::Packing p = thicken::make_packing(n, L, seed, {}, report);
    benchmark::DoNotOptimize(p.x.data());
  }
  state.counters["N"] = static_cast<double>(n);
  state.counters["phi"] = phi;
  state.counters["fire_iter"] = static_cast<double>(report.iterations);
  state.counters["builds"] = static_cast<double>(report.list_builds);
  state.counters["min_dist"] = report.min_distance;
  state.counters["particles/s"] =
      benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate);
}

void BM_Packing(benchmark::State& state) { run_packing(state, state.range(0), state.range(1) / 1000.0, 1); }
BENCHMARK(BM_Packing)
    ->ArgNames({"N", "phi_x1000"})
    ->Args({13500, 560})
    ->Args({100000, 560})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

bool take(std::string_view arg, std::string_view key, std::string& value) {
  if (arg.substr(0, key.size()) != key) return false;
  value = std::string(arg.substr(key.size()));
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  // Our own flags are removed before Google Benchmark sees the rest.
  std::vector<char*> rest{argv[0]};
  std::int64_t extra_n = 0;
  double extra_phi = 0.56;
  std::uint64_t extra_seed = 1;
  for (int i = 1; i < argc; ++i) {
    std::string v;
    if (take(argv[i], "--packing_n=", v))
      extra_n = std::atoll(v.c_str());
    else if (take(argv[i], "--packing_phi=", v))
      extra_phi = std::atof(v.c_str());
    else if (take(argv[i], "--packing_seed=", v))
      extra_seed = std::strtoull(v.c_str(), nullptr, 10);
    else
      rest.push_back(argv[i]);
  }
  if (extra_n > 0) {
    const std::string name = "BM_Packing/N:" + std::to_string(extra_n) + "/phi:" + std::to_string(extra_phi);
    benchmark::RegisterBenchmark(name.c_str(), run_packing, extra_n, extra_phi, extra_seed)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime()
        ->Iterations(1);  // one 1e6 packing is already tens of seconds
  }
  int rest_argc = static_cast<int>(rest.size());
  benchmark::Initialize(&rest_argc, rest.data());
  if (benchmark::ReportUnrecognizedArguments(rest_argc, rest.data())) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
