// thicken as a library: a scene built in code, a short sheared run through the run loop of
// thicken::run (the one `thicken run` uses), its relative viscosity from the stress series (averaged
// as `thicken run` averages it) and the contact network of the final state analysed by
// thicken::analysis.
//
//   shear_in_code [SCENE.toml]
//
// With SCENE.toml it also writes the scene it ran (io::scene_to_toml), so that `thicken run
// SCENE.toml` can run the same system: both start from the same packing and step the same way, so
// both give the same eta_r (tests/install/test_install.sh).
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <vector>

#include "analysis/analyzer.hpp"
#include "analysis/mean_error.hpp"
#include "engine/errors.hpp"
#include "engine/packing.hpp"
#include "engine/simulation.hpp"
#include "io/scene.hpp"
#include "run/initial_state.hpp"
#include "run/run.hpp"

using namespace thicken;

int main(int argc, char** argv) try {
  // A few hundred spheres at phi = 0.5, sheared at rate 5 with contacts 10x softer than the paper's
  // (k0 = 1e6: a 3x longer time step, so that the run takes seconds).
  Scene scene;
  scene.system.N = 300;
  scene.system.phi = 0.5;
  scene.system.L = packing_box_length(scene.system.N, scene.system.phi);
  scene.system.seed = 7;
  scene.flow.rate = 5.0;
  scene.contact.k0 = 1e6;
  scene.run.strain = 1.0;
  scene.run.strain_min = 0.5;  // eta_r averages the samples after strain 0.5
  scene.output.sample_every = 0.01;
  scene.analysis.sample_every = 0.1;

  // The scene's packing (system.init = "pack"), velocities on the imposed flow.
  Simulation sim(scene, run::make_initial_state(scene));
  const Physics& ph = sim.physics();

  // One sample every sample_every of strain: the mean stress of its steps (stress_every = 1).
  run::Run r(sim, run::make_cadence(scene, ph), scene.run.strain_min);
  r.advance();
  if (r.failed()) throw NumericalError(r.failure());
  const analysis::MeanEstimate eta = analysis::estimate_mean(r.series().late(r.series().eta_r));
  const std::uint64_t steps = r.last_step();

  // The final state as a plain snapshot (positions in tag order); without contacts given, the
  // analysis finds the touching pairs itself, which must be the engine's contacts.
  analysis::Snapshot snap;
  std::vector<double> pos;
  sim.state_in_tag_order(pos, 0);
  const std::size_t n = pos.size() / 3;
  snap.strain = sim.strain();
  for (int d = 0; d < 3; ++d) snap.L[d] = sim.box().L[d];
  snap.le_offset = sim.box().offset;
  snap.x.resize(n), snap.y.resize(n), snap.z.resize(n);
  for (std::size_t i = 0; i < n; ++i) snap.x[i] = pos[3 * i], snap.y[i] = pos[3 * i + 1], snap.z[i] = pos[3 * i + 2];
  analysis::AnalysisOptions aopt;
  aopt.k = {2, 4};
  analysis::Analyzer analyzer(aopt);
  const analysis::SampleResult res = analyzer.analyze(snap);

  std::printf("N %zu\n", n);
  std::printf("steps %llu dt %.6g\n", static_cast<unsigned long long>(steps), ph.dt);
  std::printf("eta_r %.17g\n", eta.mean);
  std::printf("eta_r_error %.17g\n", eta.error);
  std::printf("eta_r_samples %lld\n", static_cast<long long>(eta.n));
  std::printf("contacts_engine %lld\n", static_cast<long long>(sim.last_forces().contacts));
  std::printf("contacts_analysis %lld\n", static_cast<long long>(res.n_contacts));
  for (const auto& kr : res.kneighbour)
    std::printf("k %d: k-particles %lld, largest cluster %lld, R %d\n", kr.k, static_cast<long long>(kr.n_kparticles),
                static_cast<long long>(kr.largest), int(kr.percolating));

  if (argc > 1) {
    std::ofstream f(argv[1]);
    f << io::scene_to_toml(scene);
    if (!f) throw InputError(std::string(argv[1]) + ": cannot write the scene");
  }
  return 0;
} catch (const InputError& e) {
  std::fprintf(stderr, "shear_in_code: %s\n", e.what());
  return 2;
} catch (const NumericalError& e) {
  std::fprintf(stderr, "shear_in_code: numerical failure: %s\n", e.what());
  return 3;
}
