#pragma once
// Unit-variance noise from Philox4x64-10, keyed by (seed, consumer) with counter (step, particle or
// pair): a value depends only on who asks and when, never on thread count or particle order.
// One call gives 256 random bits, used as eight 32-bit uniforms. Gaussian (Box-Muller) or uniform
// with the same variance, as LAMMPS' fix langevin and pair brownian use: a sum of many steps is
// Gaussian either way (Duenweg & Paul 1991), and uniform skips log and sincos.
#include <Random123/philox.h>
#include <Random123/uniform.hpp>

#include <cmath>
#include <cstdint>

namespace thicken {

enum class NoiseConsumer : std::uint64_t { particle = 1, pair = 2 };

class ThermalNoise {
 public:
  ThermalNoise(std::uint64_t seed, NoiseConsumer who, bool gaussian = false) : gaussian_(gaussian) {
    key_ = {{seed, static_cast<std::uint64_t>(who)}};
  }

  bool gaussian() const { return gaussian_; }

  // The 256 random bits for (step, a, b): four 64-bit words, each two 32-bit uniforms (low half first).
  void words(std::uint64_t step, std::uint32_t a, std::uint32_t b, std::uint64_t w[4]) const {
    const r123::Philox4x64::ctr_type c = {{step, (std::uint64_t(a) << 32) | b, 0, 0}};
    const auto r = rng_(c, key_);
    for (int k = 0; k < 4; ++k) w[k] = r[k];
  }

  // One 32-bit uniform as a unit-variance number on (-sqrt 3, sqrt 3] (the non-Gaussian mode).
  static double uniform_unit(std::uint32_t u) { return (r123::u01<double>(u) - 0.5) * 3.4641016151377544; }

  // Eight unit-variance numbers for (step, a, b).
  void unit8(std::uint64_t step, std::uint32_t a, std::uint32_t b, double g[8]) const {
    std::uint64_t w[4];
    words(step, a, b, w);
    std::uint32_t u[8];
    for (int k = 0; k < 4; ++k) {
      u[2 * k] = static_cast<std::uint32_t>(w[k]);
      u[2 * k + 1] = static_cast<std::uint32_t>(w[k] >> 32);
    }
    if (!gaussian_) {  // uniform on (-sqrt 3, sqrt 3]: variance 1
      for (int k = 0; k < 8; ++k) g[k] = uniform_unit(u[k]);
      return;
    }
    for (int k = 0; k < 4; ++k) {
      const double rad = std::sqrt(-2.0 * std::log(r123::u01<double>(u[2 * k])));
      const double th = 2.0 * M_PI * r123::u01<double>(u[2 * k + 1]);
      g[2 * k] = rad * std::cos(th);
      g[2 * k + 1] = rad * std::sin(th);
    }
  }

 private:
  bool gaussian_;
  r123::Philox4x64 rng_;
  r123::Philox4x64::key_type key_;
};

}  // namespace thicken
