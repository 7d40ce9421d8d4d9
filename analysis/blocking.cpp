#include "analysis/blocking.hpp"

#include <algorithm>
#include <cmath>

namespace thicken::analysis {

namespace {

// 99 % quantile of chi^2 with df degrees of freedom, Wilson-Hilferty (within 1 % for df >= 1).
double chi2_q99(int df) {
  const double z = 2.3263478740408408, k = df;
  const double t = 1.0 - 2.0 / (9.0 * k) + z * std::sqrt(2.0 / (9.0 * k));
  return k * t * t * t;
}

}  // namespace

BlockingResult blocking_standard_error(std::span<const double> x) {
  BlockingResult r;
  std::vector<double> y(x.begin(), x.end());
  if (y.empty()) return r;
  double sum = 0;
  for (const double v : y) sum += v;
  r.mean = sum / double(y.size());
  std::vector<double> gamma_over_s2;  // (gamma_k / s_k)^2 per level
  while (y.size() >= 2) {
    const std::size_t n = y.size();
    double m = 0;
    for (const double v : y) m += v;
    m /= double(n);
    double s = 0, g = 0;
    for (std::size_t i = 0; i < n; ++i) s += (y[i] - m) * (y[i] - m);
    for (std::size_t i = 0; i + 1 < n; ++i) g += (y[i] - m) * (y[i + 1] - m);
    s /= double(n);
    g /= double(n);
    BlockingLevel lv;
    lv.n = static_cast<std::int64_t>(n);
    lv.error = std::sqrt(s / double(n - 1));
    lv.error_of_error = lv.error / std::sqrt(2.0 * double(n - 1));
    r.levels.push_back(lv);
    gamma_over_s2.push_back(s > 0 ? (g / s) * (g / s) : 0.0);
    for (std::size_t i = 0; i < n / 2; ++i) y[i] = 0.5 * (y[2 * i] + y[2 * i + 1]);
    y.resize(n / 2);
  }
  const int d = static_cast<int>(r.levels.size());
  if (d == 0) return r;
  // M_j from the top level down
  std::vector<double> M(d);
  double acc = 0;
  for (int j = d - 1; j >= 0; --j) {
    acc += double(r.levels[j].n) * gamma_over_s2[j];
    M[j] = acc;
  }
  for (int j = 0; j < d; ++j) {
    if (M[j] < chi2_q99(d - j)) {
      // One level past the test when it still has 16 blocks: the variance of blocks of length B
      // lacks about tau_int / B of the true one, which the test cannot resolve; doubling B halves
      // that bias (an AR(1) check in tests/analysis/test_statistics.cpp shows 8 % -> 3 %).
      if (j + 1 < d && r.levels[j + 1].n >= 16) ++j;
      r.level = j;
      r.error = r.levels[j].error;
      r.converged = j < d - 1;  // the top level alone has one pair: it proves nothing
      if (r.converged) return r;
      break;
    }
  }
  // no plateau: the most conservative level that still has 16 blocks (or the first level)
  r.converged = false;
  r.level = 0;
  for (int j = 0; j < d; ++j)
    if (r.levels[j].n >= 16 && r.levels[j].error > r.levels[r.level].error) r.level = j;
  r.error = r.levels[r.level].error;
  return r;
}

}  // namespace thicken::analysis
