// A force pass whose busiest chunk gained pairs since the pass object's first call must give the
// same forces as a fresh pass object (the scratch buffers grow with the pairs per chunk).
//
// Scratch::reserve once returned early whenever c <= cap, the size allocated for the first pass's
// pairs plus 64; the vector loops (expand_rows, the contact pick) store whole 8-wide vectors, up to
// c rounded up to 8, so a chunk with c in (8 floor(cap / 8), cap] pairs wrote up to 7 doubles past
// each array: wrong forces, and heap corruption past the last one (found as a "malloc(): corrupted
// top size" abort in a sheared dilute gas with a large skin, and by AddressSanitizer).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "engine/pair_forces.hpp"
#include "engine/pair_list.hpp"
#include "helpers.hpp"

using namespace thicken;
using namespace thicken::testing;

TEST(PairScratch, PassAfterTheBusiestChunkGrewEqualsAFreshPass) {
  // 64 particles (one chunk of rows) in a dense lubricated cluster; the listed pairs are set by the
  // list range: first 5 pairs (the pass sizes its buffers for 5 + 64), then 67, which the buffers
  // hold but the vector loops round up to 72.
  Scene s = bare_scene();
  s.contact.enabled = true;
  s.contact.k = 1e4;
  s.contact.mu = 0.0;
  s.lubrication.enabled = true;
  s.drag.eta0 = 1.0;
  const Physics ph = make_physics(s);
  const InitialState st = jittered_lattice(4, 0.5, 0.1, 2);  // 64 particles, box 4.06
  Particles p;
  p.resize(st.x.size());
  Box box;
  box.set_lengths(st.L[0], st.L[1], st.L[2]);
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.x[i] = st.x[i], p.y[i] = st.y[i], p.z[i] = st.z[i];
    p.vx[i] = std::sin(1.0 + i), p.vy[i] = std::cos(2.0 * i), p.vz[i] = std::sin(3.0 * i);
  }
  std::vector<double> d;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i], dz = p.z[j] - p.z[i];
      box.minimum_image(dx, dy, dz);
      d.push_back(std::sqrt(dx * dx + dy * dy + dz * dz));
    }
  std::sort(d.begin(), d.end());
  const auto range_for = [&](std::size_t pairs) { return 0.5 * (d[pairs - 1] + d[pairs]); };
  PairListBuilder builder;
  PairList small, large;
  builder.rebuild(p, box, range_for(5), 0.0, small);
  builder.rebuild(p, box, range_for(67), 0.0, large);
  ASSERT_EQ(small.pairs(), 5u);
  ASSERT_EQ(large.pairs(), 67u);

  PairForces reused(ph, 1), fresh(ph, 1);
  Particles a = p, b = p;
  reused.compute(a, box, small, 1, 0.0, false);
  reused.compute(a, box, large, 1, 0.0, false);
  fresh.compute(b, box, large, 1, 0.0, false);
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_EQ(a.fx[i], b.fx[i]) << "particle " << i;
    EXPECT_EQ(a.fy[i], b.fy[i]) << "particle " << i;
    EXPECT_EQ(a.fz[i], b.fz[i]) << "particle " << i;
  }
}
