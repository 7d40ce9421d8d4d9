#pragma once
// Unit-variance noise from Philox4x32-10, keyed by (seed, consumer) with counter (step, particle or
// pair, block): a value depends only on who asks and when, never on thread count or particle order.
// Gaussian (Box-Muller) or uniform with the same variance, as LAMMPS' fix langevin and pair brownian
// use: a sum of many steps is Gaussian either way (Duenweg & Paul 1991), and uniform skips log/sincos.
#include <Random123/philox.h>
#include <Random123/uniform.hpp>

#include <cmath>
#include <cstdint>

namespace thicken {

enum class NoiseConsumer : std::uint32_t { particle = 1, pair = 2 };

class ThermalNoise {
 public:
  ThermalNoise(std::uint64_t seed, NoiseConsumer who, bool gaussian = false) : gaussian_(gaussian) {
    key_ = {{static_cast<std::uint32_t>(seed),
             static_cast<std::uint32_t>(seed >> 32) ^ (static_cast<std::uint32_t>(who) * 0x9E3779B9u)}};
  }

  // Four unit-variance numbers for (step, a, b, block).
  void unit4(std::uint64_t step, std::uint32_t a, std::uint32_t b, std::uint32_t block, double g[4]) const {
    r123::Philox4x32::ctr_type c = {{static_cast<std::uint32_t>(step), a, b,
                                     (static_cast<std::uint32_t>(step >> 32) << 8) | block}};
    const auto r = rng_(c, key_);
    if (!gaussian_) {  // uniform on (-sqrt 3, sqrt 3]: variance 1
      for (int k = 0; k < 4; ++k) g[k] = (r123::u01<double>(r[k]) - 0.5) * 3.4641016151377544;
      return;
    }
    for (int k = 0; k < 2; ++k) {
      const double u1 = r123::u01<double>(r[2 * k]);
      const double u2 = r123::u01<double>(r[2 * k + 1]);
      const double rad = std::sqrt(-2.0 * std::log(u1));
      const double th = 2.0 * M_PI * u2;
      g[2 * k] = rad * std::cos(th);
      g[2 * k + 1] = rad * std::sin(th);
    }
  }

 private:
  bool gaussian_;
  r123::Philox4x32 rng_;
  r123::Philox4x32::key_type key_;
};

}  // namespace thicken
