// The model's one exact symmetry (docs/science.md, "The scaling of the equations"): with m and d
// fixed, time t -> t / lambda and (rate, eta0, k0, kT) -> (lambda rate, lambda eta0, lambda k0,
// lambda^2 kT) map every trajectory onto another, the positions unchanged, velocities and spins times
// lambda, forces and stresses times lambda^2, so eta_r and the paper's X = (sigma / eta0) sqrt(m / k)
// are invariant. With lambda = 4 every factor, and every square root the engine takes of one, is a
// power of two: the two runs agree bit for bit. At a fixed kT the noise alone breaks the map.
#include <gtest/gtest.h>

#include <vector>

#include "engine/packing.hpp"
#include "helpers.hpp"

using namespace thicken;
using namespace thicken::testing;

namespace {

struct Sheared {
  std::vector<double> x, v, w;
  StressByTerm stress;
  double time = 0, strain = 0;
};

// Every term of the model on: contacts with friction and a dashpot, lubrication with its noise,
// drag with its noise. 300 spheres at phi = 0.56, 3000 steps of dt auto.
Sheared shear(double lambda, double kT) {
  const int N = 300;
  const InitialState st = packed(N, 0.56, 7);
  Scene s;
  s.flow.rate = 3.0 * lambda;
  s.contact.k0 = 1e6 * lambda;
  s.contact.mu = 1.0;
  s.contact.damping_ratio = 0.7;
  s.drag.eta0 = 0.5 * lambda;
  s.thermal.kT = kT;
  s.system.seed = 11;
  Simulation sim(s, st);
  Sheared r;
  for (int k = 0; k < 3000; ++k) sim.step(k >= 2990, &r.stress);
  sim.state_in_tag_order(r.x, 0);
  sim.state_in_tag_order(r.v, 1);
  sim.state_in_tag_order(r.w, 2);
  r.time = sim.time(), r.strain = sim.strain();
  return r;
}

}  // namespace

TEST(TimeScaleSymmetry, RateEta0K0TimesLambdaAndKTTimesLambdaSquaredIsTheSameRun) {
  const double lambda = 4;
  const Sheared a = shear(1, 0.25), b = shear(lambda, 0.25 * lambda * lambda);
  ASSERT_EQ(a.strain, b.strain);
  ASSERT_EQ(a.time, lambda * b.time);
  for (std::size_t i = 0; i < a.x.size(); ++i) {
    ASSERT_EQ(a.x[i], b.x[i]) << "position " << i;
    ASSERT_EQ(lambda * a.v[i], b.v[i]) << "velocity " << i;
    ASSERT_EQ(lambda * a.w[i], b.w[i]) << "spin " << i;
  }
  for (int t = 0; t < NTERMS; ++t)
    for (int c = 0; c < 6; ++c) ASSERT_EQ(lambda * lambda * a.stress.term[t][c], b.stress.term[t][c]) << kTermNames[t];
  // The run is not trivial: every term carries stress (but the repulsion, off here: its force is
  // not one the time scale carries).
  for (int t = 0; t < NTERMS; ++t) {
    if (t != REPULSION) {
      EXPECT_NE(a.stress.term[t][XZ], 0.0) << kTermNames[t];
    }
  }
}

TEST(TimeScaleSymmetry, AtAFixedKTOnlyTheNoiseBreaksIt) {
  // The same map with kT held at 0.25: the noise is relatively lambda^2 weaker, and the runs part.
  const Sheared a = shear(1, 0.25), b = shear(4, 0.25);
  std::size_t differ = 0;
  for (std::size_t i = 0; i < a.x.size(); ++i) differ += a.x[i] != b.x[i];
  EXPECT_GT(differ, a.x.size() / 2);
  // Without noise the map is exact again.
  const Sheared c = shear(1, 0), d = shear(4, 0);
  for (std::size_t i = 0; i < c.x.size(); ++i) ASSERT_EQ(c.x[i], d.x[i]) << "position " << i;
}
