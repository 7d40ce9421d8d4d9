// At a small dt the exact pair dissipation (D, integrator.pair_dissipation = "exact") and explicit
// Verlet integrate the same model: a sheared suspension gives the same eta_r, the same lubrication
// and contact parts of it (D's impulse virial stands for the squeeze and dashpot forces of the pass)
// and the same contacts per particle, within their errors.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "analysis/mean_error.hpp"
#include "helpers.hpp"

using namespace thicken;

namespace {

struct Sheared {
  analysis::MeanEstimate eta, lubrication, contact, contacts;
};

// N = 256 at phi 0.55, rate 1, soft contacts (k = 1e4) with a critical dashpot, delta = 0.01,
// kT = 1 with the pair noise, dt = 5e-5 (a third of explicit Verlet's auto dt, 1.56e-4: gamma dt of
// a squeezed contact 0.04). Stress every step, averaged per 0.01 of strain; samples after strain 1.
Sheared shear(const char* dissipation, std::uint64_t seed, double strain) {
  Scene s;
  s.flow.rate = 1.0;
  s.contact.k0 = 1e4;
  s.contact.damping_ratio = 1.0;
  s.lubrication.delta = 0.01;
  s.thermal.lubrication_noise = true;
  s.integrator.dt = 5e-5;
  s.integrator.pair_dissipation = dissipation;
  s.system.seed = seed;
  const std::int64_t n = 256;
  Simulation sim(s, thicken::testing::packed(n, 0.55, seed));
  const Physics& ph = sim.physics();
  const int per_sample = static_cast<int>(std::lround(0.01 / ph.strain_per_step()));
  std::vector<double> eta, lub, contact, contacts;
  StressByTerm acc;
  double touching = 0;
  for (std::uint64_t k = 1; k <= ph.steps_of(strain); ++k) {
    sim.step(true, &acc);
    touching += 2.0 * double(sim.last_forces().contacts) / double(n);
    if (k % per_sample) continue;
    if (sim.strain() > 1.0) {
      eta.push_back(ph.eta_r(acc.total()[XZ]) / per_sample);
      lub.push_back(ph.eta_r(acc.term[LUBRICATION][XZ]) / per_sample);
      contact.push_back(ph.eta_r(acc.term[CONTACT][XZ]) / per_sample);
      contacts.push_back(touching / per_sample);
    }
    acc = StressByTerm{}, touching = 0;
  }
  return {analysis::estimate_mean(eta), analysis::estimate_mean(lub), analysis::estimate_mean(contact),
          analysis::estimate_mean(contacts)};
}

// Within 3.5 combined errors; and those errors below max_relative of the value, so that the check
// could see a lost term (the lubrication part is measured to 2 %, eta_r and its contact part to 12-14 %).
void expect_agree(const char* what, const analysis::MeanEstimate& a, const analysis::MeanEstimate& b,
                  double max_relative) {
  const double sigma = std::hypot(a.error, b.error);
  std::printf("%-12s explicit %.4f +- %.4f, exact %.4f +- %.4f (%.1f sigma)\n", what, a.mean, a.error, b.mean, b.error,
              std::abs(a.mean - b.mean) / sigma);
  EXPECT_NEAR(a.mean, b.mean, 3.5 * sigma) << what;
  EXPECT_LT(sigma, max_relative * std::abs(a.mean)) << what << ": too noisy to tell";
}

}  // namespace

TEST(PairDissipation, ShearedStressAgreesWithExplicitAtSmallDt) {
  // Independent seeds: the difference has the combined error of the two estimates.
  const Sheared a = shear("explicit", 1, 8.0), b = shear("exact", 2, 8.0);
  expect_agree("eta_r", a.eta, b.eta, 0.2);
  expect_agree("lubrication", a.lubrication, b.lubrication, 0.05);
  expect_agree("contact", a.contact, b.contact, 0.25);
  expect_agree("contacts", a.contacts, b.contacts, 0.06);
}
