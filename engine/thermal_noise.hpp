#pragma once
// Unit-variance noise from Philox4x32-10, keyed by (seed, consumer) with counter (step, particle or
// pair): a value depends only on who asks and when, never on thread count or particle order.
// Two calls give 256 random bits, used as eight 32-bit uniforms. Gaussian (Box-Muller) or uniform
// with the same variance, as LAMMPS' fix langevin and pair brownian use: a sum of many steps is
// Gaussian either way (Duenweg & Paul 1991), and uniform skips log and sincos.
// Key = {seed (< 2^32), consumer}; counter of call c (0 or 1) for (step, a, b) =
// {a, b, low 32 bits of step, (high 32 bits of step) << 1 | c}: distinct for steps < 2^63.
// Philox4x32 rather than 4x64: a round is two 32 x 32 -> 64-bit products, one vector multiply each,
// whereas 4x64 builds each of its two 64 x 64 -> 128-bit products from four of them plus carries
// (no vector instruction gives the high half): half the cost of the bits, calls included.
#include <Random123/philox.h>
#include <Random123/uniform.hpp>

#include <cmath>
#include <cstdint>
#include <string>
#if defined(__AVX512F__)
#include <immintrin.h>
#endif

#include "engine/errors.hpp"

namespace thicken {

enum class NoiseConsumer : std::uint32_t { particle = 1, pair = 2 };

class ThermalNoise {
 public:
  ThermalNoise(std::uint64_t seed, NoiseConsumer who, bool gaussian = false) : gaussian_(gaussian) {
    if (seed >> 32)  // the key holds 32 bits of it: larger seeds would repeat smaller ones' noise
      throw InputError("system.seed: must be < 2^32 (4294967296), got " + std::to_string(seed));
    key_ = {{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(who)}};
  }

  bool gaussian() const { return gaussian_; }

  // The 256 random bits for (step, a, b): four 64-bit words, each two 32-bit uniforms (low half
  // first). Call 0 gives w[0] = out1:out0 and w[1] = out3:out2 (high:low), call 1 likewise w[2], w[3].
  void words(std::uint64_t step, std::uint32_t a, std::uint32_t b, std::uint64_t w[4]) const {
    const auto s0 = static_cast<std::uint32_t>(step), s1 = static_cast<std::uint32_t>(step >> 32) << 1;
    for (std::uint32_t call = 0; call < 2; ++call) {
      const r123::Philox4x32::ctr_type c = {{a, b, s0, s1 | call}};
      const auto r = rng_(c, key_);
      w[2 * call] = (std::uint64_t(r[1]) << 32) | r[0];
      w[2 * call + 1] = (std::uint64_t(r[3]) << 32) | r[2];
    }
  }

  // words() for (step, a, b) = (step, ctr1[m] >> 32, low 32 bits of ctr1[m]), m < count, into
  // w0[m] .. w3[m]: Philox4x32-10 written out so that GCC vectorises it across m. Each 32-bit state
  // word lives in a 64-bit lane, so that a product is one 64-bit lane multiply: its 64-bit result
  // is the full 32 x 32-bit product, hi in the upper half and lo in the lower. The upper halves of
  // the lanes are left holding garbage where that saves an operation: such a half only ever reaches
  // another upper half (xor), a product through the mask of the operand, or an output through a
  // mask or a shift left by 32, so the result is bitwise equal to words()
  // (tests/engine/test_drag_thermal.cpp). With AVX-512 the counters go 8 at a time through
  // vpmuludq, which multiplies the low halves of the lanes directly (GCC's own vectorisation of the
  // loop below masks and uses vpmullq, 1.3x slower); the loop does the rest and other targets.
  void words_batch(std::uint64_t step, const std::uint64_t* __restrict ctr1, std::int32_t count,
                   std::uint64_t* __restrict w0, std::uint64_t* __restrict w1, std::uint64_t* __restrict w2,
                   std::uint64_t* __restrict w3) const {
    constexpr std::uint64_t kLow = 0xffffffffULL;
    constexpr std::uint64_t kM0 = 0xD2511F53U, kM1 = 0xCD9E8D57U;  // multipliers
    constexpr std::uint32_t kW0 = 0x9E3779B9U, kW1 = 0xBB67AE85U;  // key increments
    std::uint64_t k0[10], k1[10];  // the key of each round (32 bits)
    std::uint32_t r0 = key_[0], r1 = key_[1];
    for (int r = 0; r < 10; ++r) k0[r] = r0, k1[r] = r1, r0 += kW0, r1 += kW1;
    const std::uint64_t s0 = step, s1 = (step >> 32) << 1;  // low 32 bits = counter words 2 and 3
    std::int32_t m = 0;
#if defined(__AVX512F__)
    {
      const __m512i m0 = _mm512_set1_epi64(kM0), m1 = _mm512_set1_epi64(kM1), low = _mm512_set1_epi64(kLow);
      const __m512i c2 = _mm512_set1_epi64(s0), c3 = _mm512_set1_epi64(s1), c3y = _mm512_set1_epi64(s1 | 1);
      for (; m + 8 <= count; m += 8) {
        const __m512i c = _mm512_loadu_si512(ctr1 + m);
        __m512i x0 = _mm512_srli_epi64(c, 32), x1 = c, x2 = c2, x3 = c3;
        __m512i y0 = x0, y1 = c, y2 = c2, y3 = c3y;
        for (int r = 0; r < 10; ++r) {  // the same operations as the loop below, lane for lane
          const __m512i key0 = _mm512_set1_epi64(k0[r]), key1 = _mm512_set1_epi64(k1[r]);
          const __m512i px0 = _mm512_mul_epu32(x0, m0), px1 = _mm512_mul_epu32(x2, m1);
          const __m512i py0 = _mm512_mul_epu32(y0, m0), py1 = _mm512_mul_epu32(y2, m1);
          x0 = _mm512_xor_si512(_mm512_xor_si512(_mm512_srli_epi64(px1, 32), x1), key0), x1 = px1;
          x2 = _mm512_xor_si512(_mm512_xor_si512(_mm512_srli_epi64(px0, 32), x3), key1), x3 = px0;
          y0 = _mm512_xor_si512(_mm512_xor_si512(_mm512_srli_epi64(py1, 32), y1), key0), y1 = py1;
          y2 = _mm512_xor_si512(_mm512_xor_si512(_mm512_srli_epi64(py0, 32), y3), key1), y3 = py0;
        }
        const auto join = [&](__m512i hi, __m512i lo) {
          return _mm512_or_si512(_mm512_slli_epi64(hi, 32), _mm512_and_si512(lo, low));
        };
        _mm512_storeu_si512(w0 + m, join(x1, x0));
        _mm512_storeu_si512(w1 + m, join(x3, x2));
        _mm512_storeu_si512(w2 + m, join(y1, y0));
        _mm512_storeu_si512(w3 + m, join(y3, y2));
      }
    }
#endif
#pragma GCC ivdep
    for (; m < count; ++m) {
      // Both calls at once (independent chains for the pipeline); x = call 0, y = call 1.
      std::uint64_t x0 = ctr1[m] >> 32, x1 = ctr1[m], x2 = s0, x3 = s1;
      std::uint64_t y0 = x0, y1 = x1, y2 = s0, y3 = s1 | 1;
#pragma GCC unroll 10
      for (int r = 0; r < 10; ++r) {
        const std::uint64_t px0 = kM0 * (x0 & kLow), px1 = kM1 * (x2 & kLow);
        const std::uint64_t py0 = kM0 * (y0 & kLow), py1 = kM1 * (y2 & kLow);
        x0 = (px1 >> 32) ^ x1 ^ k0[r], x1 = px1, x2 = (px0 >> 32) ^ x3 ^ k1[r], x3 = px0;
        y0 = (py1 >> 32) ^ y1 ^ k0[r], y1 = py1, y2 = (py0 >> 32) ^ y3 ^ k1[r], y3 = py0;
      }
      w0[m] = (x1 << 32) | (x0 & kLow), w1[m] = (x3 << 32) | (x2 & kLow);
      w2[m] = (y1 << 32) | (y0 & kLow), w3[m] = (y3 << 32) | (y2 & kLow);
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
  bool gaussian_;
  r123::Philox4x32 rng_;
  r123::Philox4x32::key_type key_;
};

}  // namespace thicken
