#pragma once
// Welch power spectral density of a uniformly sampled series (issue 3, the stress spectrum of
// sigma_xz against strain), matching scipy.signal.welch with its defaults:
//   window = periodic Hann w[n] = 0.5 - 0.5 cos(2 pi n / M), M = segment length;
//   noverlap = M / 2 (integer division); segments start every M - noverlap samples, as many as fit
//   ((n - noverlap) / step, the tail is dropped); detrend = 'constant' (mean removed per segment,
//   before windowing); nfft = M; one-sided; scaling = 'density'; segments averaged by mean.
// Normalisation: P(f_k) = c_k |X_k|^2 / (fs sum_n w[n]^2), X_k the DFT of the windowed, detrended
// segment, c_k = 2 except at f = 0 and (M even) at Nyquist, where c_k = 1. With f_k = k fs / M,
// sum_k P(f_k) fs / M = (sum_n w^2 x_n^2) / sum_n w^2 per segment (Parseval): the integral over
// frequency is the window-weighted variance, i.e. the variance of a stationary series. Units: the
// series' unit squared per unit of fs; for sigma_xz sampled per strain, fs in samples per strain.
// If the series is shorter than the segment, the segment shrinks to the series (as scipy does).
#include <span>
#include <string>
#include <vector>

namespace thicken::analysis {

struct WelchOptions {
  int segment = 256;  // samples per segment (scene: analysis.welch_segment)
  int overlap = -1;   // samples shared by consecutive segments; -1 = segment / 2
};

struct Spectrum {
  std::vector<double> frequency;  // k fs / M, k = 0 .. M/2
  std::vector<double> psd;        // one-sided density
  int segment = 0, overlap = 0, n_segments = 0;
  double fs = 0.0;
  // For the attributes of /spectrum (conventions.md)
  std::string window = "hann", detrend = "constant", scaling = "density";
};

// Throws std::invalid_argument for fs <= 0, fewer than 2 samples, segment < 2 or overlap outside
// [0, segment).
Spectrum welch(std::span<const double> x, double fs, const WelchOptions& options = {});

// The periodic Hann window of length m (scipy.signal.get_window('hann', m)).
std::vector<double> hann_window(int m);

}  // namespace thicken::analysis
