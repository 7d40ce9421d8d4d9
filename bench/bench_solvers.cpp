// Micro-benchmarks of the implicit and overdamped integrators on the peer-like sheared state
// (rate 5, k0 1e7, all terms, N = 1688): a whole step, the assembly of the resistance matrix, and
// one CG solve, next to a Verlet step on the same state. Items = particles.
//   build/bench/bench_solvers
#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <string>

#include "engine/dissipative_integrator.hpp"
#include "engine/packing.hpp"
#include "engine/resistance.hpp"
#include "engine/simulation.hpp"

using namespace thicken;

namespace {

constexpr std::int64_t kN = 1688;

Simulation& sheared(const std::string& type) {
  static std::map<std::string, std::unique_ptr<Simulation>> cache;
  auto& slot = cache[type];
  if (!slot) {
    Scene s;
    s.flow.rate = 5.0;
    s.contact.k0 = 1e7;
    s.thermal.lubrication_noise = true;
    s.integrator.type = type;
    s.integrator.dt = type == "overdamped" ? 5e-9 : 5e-6;
    const Packing pk = make_packing(kN, packing_box_length(kN, 0.56), 4242);
    InitialState st;
    st.L[0] = st.L[1] = st.L[2] = pk.L;
    st.x = pk.x, st.y = pk.y, st.z = pk.z;
    slot = std::make_unique<Simulation>(s, st);
    for (int k = 0; k < (type == "overdamped" ? 20 : 500); ++k) slot->step(false);
  }
  return *slot;
}

void step(benchmark::State& state, const std::string& type) {
  Simulation& sim = sheared(type);
  const SolverStats before = sim.solver_stats();
  for (auto _ : state) sim.step(false);
  state.SetItemsProcessed(state.iterations() * kN);
  const SolverStats after = sim.solver_stats();
  if (after.solves > before.solves)
    state.counters["cg_iterations"] = double(after.iterations - before.iterations) / (after.solves - before.solves);
}

void BM_VerletStep(benchmark::State& state) { step(state, "verlet"); }
void BM_ImplicitStep(benchmark::State& state) { step(state, "implicit"); }
void BM_OverdampedStep(benchmark::State& state) { step(state, "overdamped"); }

void BM_ResistanceAssembly(benchmark::State& state) {
  Simulation& sim = sheared("implicit");
  ResistanceMatrix r(sim.physics());
  for (auto _ : state) r.assemble(sim.particles(), sim.box(), sim.pairs(), 1e5, 1e4, 1.0);
  state.SetItemsProcessed(state.iterations() * kN);
  state.counters["nonzeros_per_particle"] = double(r.matrix().nonZeros()) / kN;
}

void BM_ImplicitSolve(benchmark::State& state) {
  Simulation& sim = sheared("implicit");
  DissipativeIntegrator integ(sim.physics(), 1);
  std::uint64_t k = 1;
  for (auto _ : state) benchmark::DoNotOptimize(integ.solve(sim.particles(), sim.box(), sim.pairs(), k++));
  state.SetItemsProcessed(state.iterations() * kN);
}

}  // namespace

BENCHMARK(BM_VerletStep)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ImplicitStep)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_OverdampedStep)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ResistanceAssembly)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ImplicitSolve)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
