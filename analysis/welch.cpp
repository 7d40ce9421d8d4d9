#include "analysis/welch.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "analysis/fft_plan.hpp"

namespace thicken::analysis {

std::vector<double> hann_window(int m) {
  std::vector<double> w(m);
  for (int i = 0; i < m; ++i) w[i] = 0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * i / m);
  return w;
}

Spectrum welch(std::span<const double> x, double fs, const WelchOptions& o) {
  if (!(fs > 0.0) || !std::isfinite(fs)) throw std::invalid_argument("welch: fs must be > 0");
  const std::size_t n = x.size();
  if (n < 2) throw std::invalid_argument("welch: need at least 2 samples, got " + std::to_string(n));
  if (o.segment < 2) throw std::invalid_argument("welch: segment must be >= 2");
  const int m = n < static_cast<std::size_t>(o.segment) ? static_cast<int>(n) : o.segment;
  const int overlap = o.overlap < 0 ? m / 2 : o.overlap;
  if (overlap >= m)
    throw std::invalid_argument("welch: overlap " + std::to_string(overlap) + " must be smaller than the segment " +
                                std::to_string(m));
  const int step = m - overlap;
  const std::size_t nseg = (n - overlap) / step;
  const int nf = m / 2 + 1;

  const std::vector<double> w = hann_window(m);
  double w2 = 0.0;
  for (const double v : w) w2 += v * v;
  const fftw_plan plan = r2c_plan(m);
  FftwBuffer<double> in(m);
  FftwBuffer<fftw_complex> out(nf);

  Spectrum sp;
  sp.fs = fs;
  sp.segment = m;
  sp.overlap = overlap;
  sp.n_segments = static_cast<int>(nseg);
  sp.psd.assign(nf, 0.0);
  for (std::size_t s = 0; s < nseg; ++s) {
    const double* seg = x.data() + s * step;
    double mean = 0.0;
    for (int i = 0; i < m; ++i) mean += seg[i];
    mean /= m;
    for (int i = 0; i < m; ++i) in[i] = w[i] * (seg[i] - mean);
    fftw_execute_dft_r2c(plan, in.data(), out.data());
    for (int k = 0; k < nf; ++k) sp.psd[k] += out[k][0] * out[k][0] + out[k][1] * out[k][1];
  }
  const double scale = 1.0 / (fs * w2 * static_cast<double>(nseg));
  sp.frequency.resize(nf);
  for (int k = 0; k < nf; ++k) {
    // one-sided: the negative frequencies fold onto the positive ones, except the unpaired bins
    const bool unpaired = k == 0 || (m % 2 == 0 && k == m / 2);
    sp.psd[k] *= scale * (unpaired ? 1.0 : 2.0);
    sp.frequency[k] = k * fs / m;
  }
  return sp;
}

}  // namespace thicken::analysis
