#pragma once
// FFTW plans shared by the spectra. Planning with FFTW_ESTIMATE keeps results reproducible
// (conventions.md: no timing-dependent plan choice). Plan creation in FFTW is not thread safe, so
// plans are made once per length under a mutex and kept for the life of the process; executing a
// plan on new arrays (fftw_execute_dft_r2c) is thread safe.
#include <fftw3.h>

#include <complex>
#include <cstddef>
#include <memory>

namespace thicken::analysis {

// Plan for an out-of-place real-to-complex transform of length n (n/2 + 1 outputs), valid for any
// arrays from FftwBuffer (same alignment as the planning arrays).
fftw_plan r2c_plan(int n);

// Aligned arrays from fftw_malloc, released with fftw_free.
template <class T>
struct FftwBuffer {
  struct Free {
    void operator()(T* p) const { fftw_free(p); }
  };
  explicit FftwBuffer(std::size_t n) : p(static_cast<T*>(fftw_malloc(sizeof(T) * (n ? n : 1)))) {
    if (!p) throw std::bad_alloc();
  }
  T* data() { return p.get(); }
  T& operator[](std::size_t i) { return p.get()[i]; }
  std::unique_ptr<T, Free> p;
};

}  // namespace thicken::analysis
