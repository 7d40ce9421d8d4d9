// Initial packings (issue 2 item 3): no overlaps beyond d (1 - 1e-3) up to phi = 0.60,
// deterministic for a seed and independent of the thread count.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>
#include <random>
#include <string>

#include "engine/errors.hpp"
#include "engine/packing.hpp"

namespace {

using thicken::InputError;
using thicken::make_packing;
using thicken::Packing;
using thicken::packing_box_length;
using thicken::PackingOptions;

// O(N^2) minimum-image reference, independent of the cell list under test.
double brute_min_distance(const Packing& p) {
  const std::size_t n = p.x.size();
  double min_r2 = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      double d[3] = {p.x[j] - p.x[i], p.y[j] - p.y[i], p.z[j] - p.z[i]};
      double r2 = 0.0;
      for (double& c : d) {
        c -= p.L * std::round(c / p.L);
        r2 += c * c;
      }
      min_r2 = std::min(min_r2, r2);
    }
  return std::sqrt(min_r2);
}

void expect_inside_box(const Packing& p) {
  for (const auto* v : {&p.x, &p.y, &p.z})
    for (double c : *v) {
      ASSERT_GE(c, 0.0);
      ASSERT_LT(c, p.L);
    }
}

bool bitwise_equal(const Packing& a, const Packing& b) {
  auto same = [](const std::vector<double>& u, const std::vector<double>& v) {
    return u.size() == v.size() && std::memcmp(u.data(), v.data(), u.size() * sizeof(double)) == 0;
  };
  return a.L == b.L && same(a.x, b.x) && same(a.y, b.y) && same(a.z, b.z);
}

// Restores the OpenMP thread count a test changed.
struct ThreadGuard {
  int saved = omp_get_max_threads();
  ~ThreadGuard() { omp_set_num_threads(saved); }
};

constexpr double kMinDistance = 1.0 - 1e-3;  // the promise of issue 2 item 3

TEST(Packing, NoOverlapAtPhi056BruteForce) {
  const std::int64_t n = 2000;
  const double L = packing_box_length(n, 0.56);
  const Packing p = make_packing(n, L, 7);
  ASSERT_EQ(p.x.size(), 2000u);
  EXPECT_EQ(p.L, L);
  expect_inside_box(p);
  const double dmin = brute_min_distance(p);
  EXPECT_GE(dmin, kMinDistance);
  // The relaxation stops at half the tolerance, so it should not fall below 1 - 5e-4 either.
  EXPECT_GE(dmin, 1.0 - 5e-4);
  EXPECT_NEAR(thicken::min_pair_distance(p.x, p.y, p.z, p.L, 1.5), dmin, 1e-12);
}

TEST(Packing, NoOverlapAtPhi060BruteForce) {
  const std::int64_t n = 2000;
  const Packing p = make_packing(n, packing_box_length(n, 0.60), 11);
  expect_inside_box(p);
  EXPECT_GE(brute_min_distance(p), kMinDistance);
}

// One thread where threading is not under test: OpenMP barriers are slow on a loaded machine.
PackingOptions one_thread() {
  PackingOptions o;
  o.threads = 1;
  return o;
}

TEST(Packing, NoOverlapPaperSizeCellChecked) {
  // 13500 = the paper's middle size; the check uses the cell-list helper (validated below).
  const std::int64_t n = 13500;
  for (double phi : {0.56, 0.60}) {
    thicken::PackingReport report;
    const Packing p = make_packing(n, packing_box_length(n, phi), 3, one_thread(), report);
    const double dmin = thicken::min_pair_distance(p.x, p.y, p.z, p.L, 1.0 + PackingOptions{}.inflate);
    EXPECT_GE(dmin, kMinDistance) << "phi = " << phi;
    EXPECT_EQ(report.min_distance, dmin) << "phi = " << phi;
    EXPECT_GT(report.iterations, 0);
  }
}

TEST(Packing, ResultIsStatisticallyUniform) {
  // Relaxation moves particles by less than d: octant counts stay near N/8 (5 sigma).
  const std::int64_t n = 8000;
  const Packing p = make_packing(n, packing_box_length(n, 0.56), 5, one_thread());
  int count[8] = {};
  for (std::int64_t i = 0; i < n; ++i) ++count[(p.x[i] >= p.L / 2) + 2 * (p.y[i] >= p.L / 2) + 4 * (p.z[i] >= p.L / 2)];
  const double sigma = std::sqrt(n * (1.0 / 8) * (7.0 / 8));
  for (int c : count) EXPECT_NEAR(c, n / 8.0, 5 * sigma);
}

TEST(Packing, SameSeedBitwiseEqualDifferentSeedDiffers) {
  const std::int64_t n = 3000;
  const double L = packing_box_length(n, 0.56);
  const Packing a = make_packing(n, L, 42), b = make_packing(n, L, 42), c = make_packing(n, L, 43);
  EXPECT_TRUE(bitwise_equal(a, b));
  EXPECT_FALSE(bitwise_equal(a, c));
  int same = 0;
  for (std::int64_t i = 0; i < n; ++i) same += a.x[i] == c.x[i];
  EXPECT_LT(same, 10);
}

TEST(Packing, BitwiseEqualWithOneAndTwoThreads) {
  ThreadGuard guard;
  // 17000: two threads really run (the generator uses one per 16384 particles), over many
  // reduction chunks and cell blocks; 50: the all-pairs path.
  for (std::int64_t n : {17000, 50}) {
    const double L = packing_box_length(n, n > 64 ? 0.56 : 0.3);
    omp_set_num_threads(1);
    const Packing one = make_packing(n, L, 9);
    omp_set_num_threads(2);
    const Packing two = make_packing(n, L, 9);
    EXPECT_TRUE(bitwise_equal(one, two)) << "N = " << n;
  }
}

TEST(Packing, AboveRandomClosePackingThrows) {
  const std::int64_t n = 1000;
  EXPECT_THROW(make_packing(n, packing_box_length(n, 0.65), 1), InputError);
  try {
    make_packing(n, packing_box_length(n, 0.70), 1);
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("phi = 0.7000"), std::string::npos) << e.what();
  }
}

TEST(Packing, NonConvergenceThrowsNamingPhi) {
  const std::int64_t n = 2000;
  PackingOptions opts;
  opts.max_iterations = 20;  // far too few from random positions
  try {
    make_packing(n, packing_box_length(n, 0.60), 1, opts);
    FAIL() << "no throw";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("phi = 0.6000"), std::string::npos) << what;
    EXPECT_NE(what.find("lower phi"), std::string::npos) << what;
  }
}

TEST(Packing, SmallSystems) {
  for (auto [n, L] :
       {std::pair<std::int64_t, double>{1, 3.0}, {2, 2.5}, {2, 10.0}, {10, 3.0}, {10, 20.0}, {100, 6.0}}) {
    const Packing p = make_packing(n, L, 1);
    ASSERT_EQ(static_cast<std::int64_t>(p.x.size()), n);
    expect_inside_box(p);
    if (n > 1) {
      EXPECT_GE(brute_min_distance(p), kMinDistance) << "N = " << n << ", L = " << L;
    }
  }
}

TEST(Packing, BadInputThrows) {
  EXPECT_THROW(make_packing(0, 10.0, 1), InputError);
  EXPECT_THROW(make_packing(10, -1.0, 1), InputError);
  EXPECT_THROW(make_packing(1, 1.5, 1), InputError);  // box smaller than twice the diameter
  PackingOptions bad;
  bad.min_distance_tolerance = 0.0;
  EXPECT_THROW(make_packing(10, 10.0, 1, bad), InputError);
  EXPECT_THROW(packing_box_length(10, 0.0), InputError);
}

TEST(Packing, BoxLengthGivesPhi) {
  const double L = packing_box_length(13500, 0.56);
  EXPECT_NEAR(13500 * std::numbers::pi / 6 / (L * L * L), 0.56, 1e-14);
}

TEST(Packing, MinPairDistanceMatchesBruteForce) {
  // Random (overlapping) points, including coordinates outside [0, L) that must be wrapped.
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-5.0, 20.0);
  Packing p;
  p.L = 15.0;
  for (int i = 0; i < 1500; ++i) {
    p.x.push_back(u(rng));
    p.y.push_back(u(rng));
    p.z.push_back(u(rng));
  }
  const double brute = brute_min_distance(p);
  ASSERT_LT(brute, 1.0);
  EXPECT_NEAR(thicken::min_pair_distance(p.x, p.y, p.z, p.L), brute, 1e-12);
  // No pair closer than the cutoff: the cutoff comes back.
  EXPECT_DOUBLE_EQ(thicken::min_pair_distance(p.x, p.y, p.z, p.L, brute / 2), brute / 2);
}

}  // namespace
