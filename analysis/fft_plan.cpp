#include "analysis/fft_plan.hpp"

#include <map>
#include <mutex>
#include <stdexcept>

namespace thicken::analysis {

fftw_plan r2c_plan(int n) {
  if (n < 1) throw std::invalid_argument("FFT length must be >= 1");
  static std::mutex mutex;
  // Never destroyed: a plan stays valid until the process ends, also for a thread still running
  // while static objects are destroyed, and LeakSanitizer sees the plans held, not leaked.
  static auto& plans = *new std::map<int, fftw_plan>;
  const std::lock_guard<std::mutex> lock(mutex);
  if (const auto it = plans.find(n); it != plans.end()) return it->second;
  FftwBuffer<double> in(n);
  FftwBuffer<fftw_complex> out(n / 2 + 1);
  const fftw_plan p = fftw_plan_dft_r2c_1d(n, in.data(), out.data(), FFTW_ESTIMATE);
  if (!p) throw std::runtime_error("FFTW could not plan a transform of length " + std::to_string(n));
  plans.emplace(n, p);
  return p;
}

}  // namespace thicken::analysis
