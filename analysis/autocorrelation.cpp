#include "analysis/autocorrelation.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "analysis/fft_plan.hpp"

namespace thicken::analysis {

namespace {

// S(t) = sum_i d_i d_{i+t} for t = 0 .. n-1, by FFT: the inverse transform of |D|^2 with D the
// transform of d zero-padded to m >= 2n (so that no product wraps around). |D|^2 is real and even,
// so its inverse is a forward real transform divided by m: one plan serves both. O(m log m) for
// every lag, where the direct sums cost O(n W) and O(n^2) when the window does not close.
std::vector<double> lag_products(const std::vector<double>& d) {
  const std::size_t n = d.size();
  std::size_t m = 2;
  while (m < 2 * n) m <<= 1;
  const fftw_plan plan = r2c_plan(static_cast<int>(m));
  FftwBuffer<double> in(m);
  FftwBuffer<fftw_complex> out(m / 2 + 1);
  for (std::size_t i = 0; i < m; ++i) in[i] = i < n ? d[i] : 0.0;
  fftw_execute_dft_r2c(plan, in.data(), out.data());
  for (std::size_t k = 0; k <= m / 2; ++k) {
    const double p = out[k][0] * out[k][0] + out[k][1] * out[k][1];
    in[k] = p;
    if (k > 0 && k < m / 2) in[m - k] = p;
  }
  fftw_execute_dft_r2c(plan, in.data(), out.data());
  std::vector<double> s(n);
  for (std::size_t t = 0; t < n; ++t) s[t] = out[t][0] / double(m);
  return s;
}

}  // namespace

double AutocorrelationTime::relative_error() const {
  return n > 0 ? std::sqrt((2.0 * double(window) + 1.0) / (2.0 * double(n))) : 0.0;
}

AutocorrelationTime autocorrelation_time(std::span<const double> x, double c, std::int64_t min_window) {
  AutocorrelationTime r;
  const std::size_t n = x.size();
  r.n = static_cast<std::int64_t>(n);
  if (n < 2) return r;
  double mean = 0;
  for (const double v : x) mean += v;
  mean /= double(n);
  std::vector<double> d(n);
  for (std::size_t i = 0; i < n; ++i) d[i] = x[i] - mean;
  double g0 = 0;
  for (const double v : d) g0 += v * v;
  g0 /= double(n);
  if (!(g0 > 0)) {  // constant: the mean is exact
    r.window_closed = true;
    return r;
  }
  const std::vector<double> lag = lag_products(d);
  double sum = 0;  // sum_{t=1}^{W} Gamma(t) / Gamma(0)
  std::size_t w = 0;
  for (std::size_t t = 1; t < n / 2; ++t) {
    sum += lag[t] / double(n - t) / g0;
    w = t;
    if (double(t) >= c * (0.5 + sum) && std::int64_t(t) >= min_window) {
      r.window_closed = true;
      break;
    }
  }
  r.window = static_cast<std::int64_t>(w);
  double cf = g0 * (1.0 + 2.0 * sum);
  cf *= 1.0 + (2.0 * double(w) + 1.0) / double(n);  // Wolff's correction for the sample mean
  const double g0c = g0 + cf / double(n);
  r.variance = g0c;
  r.tau_int = std::max(0.5, cf / (2.0 * g0c));
  r.variance_of_mean = 2.0 * r.tau_int * g0c / double(n);
  return r;
}

double integrated_autocorrelation_time(std::span<const double> x, double c) {
  return autocorrelation_time(x, c).tau_int;
}

}  // namespace thicken::analysis
