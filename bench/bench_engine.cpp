// Micro-benchmarks of the engine's parts on a sheared peer-like state (rate 5, k0 1e7, all terms):
// pair kernels, the gather, the neighbour build, the sort, and a whole step. Items = particles.
//   build/bench/bench_engine --benchmark_filter=1688
#include <benchmark/benchmark.h>
#include <omp.h>

#if defined(__AVX512F__)
#include <immintrin.h>
#endif

#include <atomic>
#include <map>
#include <memory>
#include <utility>

#include "engine/packing.hpp"
#include "engine/pair_forces.hpp"
#include "engine/pair_list.hpp"
#include "engine/simulation.hpp"
#include "engine/spin_barrier.hpp"

using namespace thicken;

namespace {

Scene peer_scene() {
  Scene s;
  s.flow.rate = 5.0;
  s.contact.k0 = 1e7;
  s.lubrication.pump = "lammps";
  s.lubrication.squeeze_log = true;
  s.thermal.lubrication_noise = true;
  s.integrator.dt = 5e-6;
  return s;
}

// One sheared state per N and shear, made once: by default a packing sheared for 3000 steps, so
// that contacts have begun to form (about 0.2 per particle at 1688).
Simulation& sheared(std::int64_t n, int steps = 3000) {
  static std::map<std::pair<std::int64_t, int>, std::unique_ptr<Simulation>> cache;
  auto& slot = cache[{n, steps}];
  if (!slot) {
    const Packing pk = make_packing(n, packing_box_length(n, 0.56), 4242);
    InitialState st;
    st.L[0] = st.L[1] = st.L[2] = pk.L;
    st.x = pk.x, st.y = pk.y, st.z = pk.z;
    slot = std::make_unique<Simulation>(peer_scene(), st);
    for (int k = 0; k < steps; ++k) slot->step(false);
  }
  return *slot;
}

// Near the steady state: 1.5 strain units (60,000 steps; about 10 s to prepare at 1688), with 1.2
// contacts per particle (1.6 after 5 strain units) against 0.2 in the first few thousand steps from
// a packing, which is all the peer benchmark runs. The contact loop weighs far more here, so an
// engine change must hold up on both: recomputing the contact kinematics in the contact loop
// gained 1.3 % on the peer benchmark and lost 6 % here (0.937, BM_Step 1.000; bench/RESULTS.md).
void BM_StepSteady(benchmark::State& state) {
  Simulation& sim = sheared(state.range(0), 60000);
  for (auto _ : state) sim.step(false);
  state.SetItemsProcessed(state.iterations() * state.range(0));
  state.counters["contacts_per_particle"] = 2.0 * static_cast<double>(sim.last_forces().contacts) / state.range(0);
}

void BM_Step(benchmark::State& state) {
  Simulation& sim = sheared(state.range(0));
  for (auto _ : state) sim.step(false);
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

void BM_StepWithStress(benchmark::State& state) {
  Simulation& sim = sheared(state.range(0));
  StressByTerm s;
  for (auto _ : state) sim.step(true, &s);
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

void BM_PairForces(benchmark::State& state) {
  Simulation& sim = sheared(state.range(0));
  Particles p = sim.particles();
  PairList list = sim.pairs();
  PairForces forces(sim.physics(), 1);
  std::uint64_t step = 1;
  for (auto _ : state) forces.compute(p, sim.box(), list, step++, sim.dt(), state.range(1) != 0);
  state.SetItemsProcessed(state.iterations() * state.range(0));
  state.counters["pairs_per_particle"] = double(list.pairs()) / p.size();
}

// The pair pass with only some terms on (bit 0 contact, 1 friction, 2 lubrication, 3 pair noise):
// differences between masks give each term's share of the step.
void BM_PairTerms(benchmark::State& state) {
  Simulation& sim = sheared(state.range(0));
  Particles p = sim.particles();
  PairList list = sim.pairs();
  Physics ph = sim.physics();
  const auto mask = state.range(1);
  ph.contact = mask & 1;
  ph.friction = ph.contact && (mask & 2);
  ph.lubrication = mask & 4;
  ph.lubrication_noise = ph.lubrication && (mask & 8);
  PairForces forces(ph, 1);
  std::uint64_t step = 1;
  for (auto _ : state) forces.compute(p, sim.box(), list, step++, sim.dt(), false);
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

void BM_Gather(benchmark::State& state) {
  Simulation& sim = sheared(state.range(0));
  Particles p = sim.particles();
  const PairList& list = sim.pairs();
  PairForces forces(sim.physics(), 1);
  PairList work = list;
  forces.compute(p, sim.box(), work, sim.steps(), sim.dt(), false);  // leaves the pending particles and buffers
  for (auto _ : state) forces.gather(p, work);
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

void BM_PairListBuild(benchmark::State& state) {
  Simulation& sim = sheared(state.range(0));
  Particles p = sim.particles();
  PairList list = sim.pairs();
  PairListBuilder builder;
  const double r_list = sim.physics().cutoff + sim.physics().skin;
  for (auto _ : state) builder.rebuild(p, sim.box(), r_list, sim.strain(), list);
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

void BM_Sort(benchmark::State& state) {
  Simulation& sim = sheared(state.range(0));
  Particles p = sim.particles();
  PairListBuilder builder;
  const double r_list = sim.physics().cutoff + sim.physics().skin;
  for (auto _ : state) builder.sort_into_cells(p, sim.box(), r_list);
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

#if defined(__AVX512F__)
// The pair loop's reads of its j particles (9 arrays indexed by the list's columns), 8 pairs at a
// time: arg 0 with 8-lane gathers, arg 1 loaded one by one into a vector. The build keeps GCC from
// emitting gathers (CMakeLists.txt, THICKEN_GATHERS) because on this project's Zen 5 the second is
// about twice as fast (10.96 against 4.52 cycles per pair, bench/RESULTS.md); this checks it on
// another machine.
void BM_ReadJ(benchmark::State& state) {
  Simulation& sim = sheared(1688);
  const Particles& p = sim.particles();
  const std::int32_t* col = sim.pairs().col.data();
  const auto np = static_cast<std::int64_t>(sim.pairs().pairs()) / 8 * 8;
  const double* src[9] = {p.x.data(),  p.y.data(),  p.z.data(),  p.vx.data(), p.vy.data(),
                          p.vz.data(), p.wx.data(), p.wy.data(), p.wz.data()};
  const bool gather = state.range(0) == 0;
  __m512d sum = _mm512_setzero_pd();
  for (auto _ : state) {
    for (std::int64_t m = 0; m < np; m += 8) {
      if (gather) {
        const __m256i j = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(col + m));
        for (const double* a : src)
          sum = _mm512_add_pd(sum, _mm512_mask_i32gather_pd(_mm512_setzero_pd(), 0xFF, j, a, 8));
      } else {
        const std::int32_t* j = col + m;
        for (const double* a : src)
          sum =
              _mm512_add_pd(sum, _mm512_set_pd(a[j[7]], a[j[6]], a[j[5]], a[j[4]], a[j[3]], a[j[2]], a[j[1]], a[j[0]]));
      }
    }
  }
  benchmark::DoNotOptimize(sum);
  state.SetItemsProcessed(state.iterations() * np);
}
#endif

// What the OpenMP runtime's synchronisation costs on this machine: one fused step has a fork and
// join and two barriers (fused_step.hpp), so these bound what a small system gains from threads.
void BM_OmpForkJoin(benchmark::State& state) {
  int sink = 0;
  for (auto _ : state) {
#pragma omp parallel
    {
      if (omp_get_thread_num() == 0) sink += omp_get_num_threads();
    }
  }
  benchmark::DoNotOptimize(sink);
}

void BM_OmpBarrier(benchmark::State& state) {  // 1000 barriers per iteration, in one region
  for (auto _ : state) {
#pragma omp parallel
    for (int k = 0; k < 1000; ++k) {
#pragma omp barrier
    }
  }
  state.SetItemsProcessed(state.iterations() * 1000);
}

void BM_SpinBarrier(benchmark::State& state) {  // the pass's own barrier (spin_barrier.hpp), the same way
  SpinBarrier barrier;
  for (auto _ : state) {
#pragma omp parallel
    for (int k = 0; k < 1000; ++k) barrier.arrive_and_wait(omp_get_num_threads());
  }
  state.SetItemsProcessed(state.iterations() * 1000);
}

// One cache line passed back and forth between two threads, a counter each one bumps in turn: what
// it costs one core to read what the other has just written (one round trip per item, two transfers).
// A vCPU that the host deschedules for a while shows up in the mean.
void BM_LineRoundTrip(benchmark::State& state) {
  constexpr int kTrips = 100000;
  if (omp_get_max_threads() < 2) {
    state.SkipWithError("needs 2 threads");
    return;
  }
  alignas(64) std::atomic<int> ball{0};
  for (auto _ : state) {
    ball.store(0);
#pragma omp parallel num_threads(2)
    if (omp_get_num_threads() == 2) {
      const int t = omp_get_thread_num();
      for (int k = 0; k < kTrips; ++k) {  // thread 0 moves on even counts, thread 1 on odd ones
        while (ball.load(std::memory_order_acquire) != 2 * k + t) spin_pause();
        ball.store(2 * k + t + 1, std::memory_order_release);
      }
    }
  }
  state.SetItemsProcessed(state.iterations() * kTrips);
}

// How fast each core computes while the other one does too: a multiply-add loop in registers (no
// memory, no sharing), the same work per thread with 1 and then 2 threads. The 2-thread time over
// the 1-thread time is each core's slowdown from its neighbour's load (on a VM, the host's power
// and scheduling): it caps what any code gains from the second core.
void BM_CoresBusy(benchmark::State& state) {
  typedef double Lanes __attribute__((vector_size(64)));
  constexpr int kChains = 12, kRounds = 200000;  // enough independent chains to fill the pipes
  const int threads = static_cast<int>(state.range(0));
  double sink = 0;
  for (auto _ : state) {
#pragma omp parallel num_threads(threads) reduction(+ : sink)
    {
      Lanes a[kChains];
      for (int k = 0; k < kChains; ++k) a[k] = Lanes{} + (1.0 + 1e-3 * k + omp_get_thread_num());
      const Lanes m = Lanes{} + 0.9999999, c = Lanes{} + 1e-9;
      for (int r = 0; r < kRounds; ++r)
        for (int k = 0; k < kChains; ++k) a[k] = a[k] * m + c;
      for (int k = 0; k < kChains; ++k) sink += a[k][0];
    }
  }
  benchmark::DoNotOptimize(sink);
  state.SetItemsProcessed(state.iterations() * kRounds * kChains * 8);  // multiply-adds per thread
}

}  // namespace

BENCHMARK(BM_Step)->Arg(1688)->Arg(13500)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_StepWithStress)->Arg(1688)->Arg(13500)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_StepSteady)->Arg(1688)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PairForces)->Args({1688, 0})->Args({1688, 1})->Args({13500, 0})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PairTerms)
    ->ArgsProduct({{1688}, {0, 1, 3, 7, 15}})
    ->ArgNames({"N", "terms"})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Gather)->Arg(1688)->Arg(13500)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PairListBuild)->Arg(1688)->Arg(13500)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Sort)->Arg(1688)->Arg(13500)->Unit(benchmark::kMicrosecond);
#if defined(__AVX512F__)
BENCHMARK(BM_ReadJ)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
#endif
BENCHMARK(BM_OmpForkJoin)->Unit(benchmark::kMicrosecond)->UseRealTime();
BENCHMARK(BM_OmpBarrier)->Unit(benchmark::kMicrosecond)->UseRealTime();
BENCHMARK(BM_SpinBarrier)->Unit(benchmark::kMicrosecond)->UseRealTime();
BENCHMARK(BM_LineRoundTrip)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_CoresBusy)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_MAIN();
