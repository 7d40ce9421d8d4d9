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

  // words() for the counters {step, ctr1[m], 0, 0}, m < count, into w0[m] .. w3[m]: Philox4x64-10
  // written out so that GCC vectorises it across m (the 64 x 64 -> 128-bit products from 32-bit
  // halves); bitwise equal to words() (tests/engine/test_drag_thermal.cpp).
  void words_batch(std::uint64_t step, const std::uint64_t* __restrict ctr1, std::int32_t count,
                   std::uint64_t* __restrict w0, std::uint64_t* __restrict w1, std::uint64_t* __restrict w2,
                   std::uint64_t* __restrict w3) const {
    constexpr std::uint64_t kM0 = 0xD2E7470EE14C6C93ULL, kM1 = 0xCA5A826395121157ULL;  // multipliers
    constexpr std::uint64_t kW0 = 0x9E3779B97F4A7C15ULL, kW1 = 0xBB67AE8584CAA73BULL;  // key increments
    std::uint64_t k0[10], k1[10];  // the key of each round
    k0[0] = key_[0], k1[0] = key_[1];
    for (int r = 1; r < 10; ++r) k0[r] = k0[r - 1] + kW0, k1[r] = k1[r - 1] + kW1;
#pragma GCC ivdep
    for (std::int32_t m = 0; m < count; ++m) {
      std::uint64_t c0 = step, c1 = ctr1[m], c2 = 0, c3 = 0;
#pragma GCC unroll 10
      for (int r = 0; r < 10; ++r) {
        std::uint64_t hi0, lo0, hi1, lo1;
        mul_wide(kM0, c0, hi0, lo0);
        mul_wide(kM1, c2, hi1, lo1);
        c0 = hi1 ^ c1 ^ k0[r];
        c1 = lo1;
        c2 = hi0 ^ c3 ^ k1[r];
        c3 = lo0;
      }
      w0[m] = c0, w1[m] = c1, w2[m] = c2, w3[m] = c3;
    }
  }

  // One 32-bit uniform as a unit-variance number on (-sqrt 3, sqrt 3] (the non-Gaussian mode).
  // Bitwise equal to (r123::u01<double>(u) - 0.5) * sqrt(12): u01 is u 2^-32 + 2^-33, and that minus
  // 1/2 is exactly (int32(u - 2^31) + 1/2) 2^-32 (34 significant bits at most), so one int-to-double
  // conversion, one addition and one product by sqrt(12) 2^-32 (a power-of-two scaling, exact) give
  // the same rounding as the three operations of the definition.
  static double uniform_unit(std::uint32_t u) {
    const auto s = static_cast<std::int32_t>(u ^ 0x80000000U);
    return (static_cast<double>(s) + 0.5) * (3.4641016151377544 * 0x1p-32);
  }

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
  // hi:lo = a * b, from four 32 x 32 -> 64-bit products (vectorisable, unlike unsigned __int128).
  // Carries in two steps, t = ah bl + (al bl >> 32) and w = al bh + low(t), neither of which can
  // overflow: 16 vector operations instead of 20.
  static void mul_wide(std::uint64_t a, std::uint64_t b, std::uint64_t& hi, std::uint64_t& lo) {
    constexpr std::uint64_t kLow = 0xffffffffULL;
    const std::uint64_t al = a & kLow, ah = a >> 32, bl = b & kLow, bh = b >> 32;
    const std::uint64_t ll = al * bl, lh = al * bh, hl = ah * bl, hh = ah * bh;
    const std::uint64_t t = hl + (ll >> 32);
    const std::uint64_t w = lh + (t & kLow);
    hi = hh + (t >> 32) + (w >> 32);
    lo = (w << 32) | (ll & kLow);
  }

  bool gaussian_;
  r123::Philox4x64 rng_;
  r123::Philox4x64::key_type key_;
};

}  // namespace thicken
