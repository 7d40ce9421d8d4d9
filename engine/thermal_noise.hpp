#pragma once
// Unit-variance noise from Philox4x32-10, keyed by (seed, consumer) with counter (step, particle or
// pair): a value depends only on who asks and when, never on thread count or particle order.
// Uniform numbers with the Gaussian's variance (the default, as LAMMPS' fix langevin and pair brownian
// use: a sum of many steps is Gaussian either way, Duenweg & Paul 1991) take one call, 128 bits as
// eight 16-bit uniforms; Gaussian ones (Box-Muller) take two calls, 256 bits as eight 32-bit uniforms.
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
#include <type_traits>
#if defined(__AVX512F__)
#include <immintrin.h>
#endif

#include "engine/errors.hpp"

namespace thicken {

// pair_mirror: the second, independent draw of a boundary pair under validation.boundary_noise.
// pair_normal: the normal mode of a pair in the exact dissipation sub-step (pair_dissipation.hpp).
enum class NoiseConsumer : std::uint32_t { particle = 1, pair = 2, pair_mirror = 3, pair_normal = 4 };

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
    for (std::uint32_t call = 0; call < 2; ++call) words_of_call(step, a, b, call, w + 2 * call);
  }

  // Call `call` (0 or 1) of words() alone: its two 64-bit words.
  void words_of_call(std::uint64_t step, std::uint32_t a, std::uint32_t b, std::uint32_t call,
                     std::uint64_t w[2]) const {
    const auto s0 = static_cast<std::uint32_t>(step), s1 = static_cast<std::uint32_t>(step >> 32) << 1;
    const r123::Philox4x32::ctr_type c = {{a, b, s0, s1 | call}};
    const auto r = rng_(c, key_);
    w[0] = (std::uint64_t(r[1]) << 32) | r[0];
    w[1] = (std::uint64_t(r[3]) << 32) | r[2];
  }

  // Call 0 of words() alone (w[0], w[1]: 128 bits) for (step, a, b) = (step, ctr1[m] >> 32, low 32
  // bits of ctr1[m]), m < count, into w0[m], w1[m]: the uniform noise's eight 16-bit numbers.
  // Philox4x32-10 written out so that it vectorises across m. Each 32-bit state word lives in a
  // 64-bit lane, so that a product is one 64-bit lane multiply: its 64-bit result is the full
  // 32 x 32-bit product, hi in the upper half and lo in the lower. The upper halves of the lanes are
  // left holding garbage where that saves an operation: such a half only ever reaches another upper
  // half (xor), a product through the mask of the operand, or an output through a mask or a shift
  // left by 32, so the result is bitwise equal to words() (tests/engine/test_drag_thermal.cpp). With
  // AVX-512 the counters go 16 at a time (two independent chains) through vpmuludq, which multiplies
  // the low halves of the lanes directly (GCC's own vectorisation of the loop below masks and uses
  // vpmullq, 1.3x slower); the loop does the rest and other targets.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"  // GCC 12's own _mm512_undefined_epi32 (a false positive)
  void words128_batch(std::uint64_t step, const std::uint64_t* __restrict ctr1, std::int32_t count,
                      std::uint64_t* __restrict w0, std::uint64_t* __restrict w1) const {
    constexpr std::uint64_t kLow = 0xffffffffULL;
    constexpr std::uint64_t kM0 = 0xD2511F53U, kM1 = 0xCD9E8D57U;  // multipliers
    constexpr std::uint32_t kW0 = 0x9E3779B9U, kW1 = 0xBB67AE85U;  // key increments
    std::uint64_t k0[10], k1[10];                                  // the key of each round (32 bits)
    std::uint32_t r0 = key_[0], r1 = key_[1];
    for (int r = 0; r < 10; ++r) k0[r] = r0, k1[r] = r1, r0 += kW0, r1 += kW1;
    const std::uint64_t s0 = step, s1 = (step >> 32) << 1;  // low 32 bits = counter words 2 and 3
    std::int32_t m = 0;
#if defined(__AVX512F__)
    {
      const __m512i m0 = _mm512_set1_epi64(kM0), m1 = _mm512_set1_epi64(kM1), low = _mm512_set1_epi64(kLow);
      const __m512i c2 = _mm512_set1_epi64(s0), c3 = _mm512_set1_epi64(s1);
      const auto join = [&](__m512i hi, __m512i lo) {
        return _mm512_or_si512(_mm512_slli_epi64(hi, 32), _mm512_and_si512(lo, low));
      };
      // `chains` independent blocks of 8 counters from m on, the same operations as the loop below.
      const auto blocks = [&](auto chains) __attribute__((always_inline)) {
        constexpr int C = decltype(chains)::value;
        __m512i x0[C], x1[C], x2[C], x3[C];
        for (int c = 0; c < C; ++c) {
          x1[c] = _mm512_loadu_si512(ctr1 + m + 8 * c);
          x0[c] = _mm512_srli_epi64(x1[c], 32), x2[c] = c2, x3[c] = c3;
        }
        for (int r = 0; r < 10; ++r) {
          const __m512i key0 = _mm512_set1_epi64(k0[r]), key1 = _mm512_set1_epi64(k1[r]);
          for (int c = 0; c < C; ++c) {
            const __m512i p0 = _mm512_mul_epu32(x0[c], m0), p1 = _mm512_mul_epu32(x2[c], m1);
            x0[c] = _mm512_xor_si512(_mm512_xor_si512(_mm512_srli_epi64(p1, 32), x1[c]), key0), x1[c] = p1;
            x2[c] = _mm512_xor_si512(_mm512_xor_si512(_mm512_srli_epi64(p0, 32), x3[c]), key1), x3[c] = p0;
          }
        }
        for (int c = 0; c < C; ++c) {
          _mm512_storeu_si512(w0 + m + 8 * c, join(x1[c], x0[c]));
          _mm512_storeu_si512(w1 + m + 8 * c, join(x3[c], x2[c]));
        }
      };
      for (; m + 16 <= count; m += 16) blocks(std::integral_constant<int, 2>{});
      for (; m + 8 <= count; m += 8) blocks(std::integral_constant<int, 1>{});
    }
#endif
#pragma GCC ivdep
    for (; m < count; ++m) {
      std::uint64_t x0 = ctr1[m] >> 32, x1 = ctr1[m], x2 = s0, x3 = s1;
#pragma GCC unroll 10
      for (int r = 0; r < 10; ++r) {
        const std::uint64_t p0 = kM0 * (x0 & kLow), p1 = kM1 * (x2 & kLow);
        x0 = (p1 >> 32) ^ x1 ^ k0[r], x1 = p1, x2 = (p0 >> 32) ^ x3 ^ k1[r], x3 = p0;
      }
      w0[m] = (x1 << 32) | (x0 & kLow), w1[m] = (x3 << 32) | (x2 & kLow);
    }
  }
#pragma GCC diagnostic pop

  // 16-bit field k (0 to 3, low first) of w as a unit-variance number in (-sqrt 3, sqrt 3): the
  // non-Gaussian mode, eight of them from one Philox call. (u 2^-16 + 2^-17 - 1/2) sqrt(12) for the
  // field u, computed exactly as (u - 2^15 + 1/2) then one product by sqrt(12) 2^-16 (a power-of-two
  // scaling): 2^16 equally spaced values, mean exactly 0, variance 1 - 2^-32. The resolution is far
  // below anything a step resolves: each kick is one of many that add up to a Gaussian.
  static double uniform16(std::uint64_t w, int k) {
    const auto s = static_cast<std::int64_t>((w >> (16 * k)) & 0xffffU) - 32768;
    return (static_cast<double>(s) + 0.5) * (3.4641016151377544 * 0x1p-16);
  }

  // Eight unit-variance numbers for (step, a, b): uniform ones are those of words128_batch.
  void unit8(std::uint64_t step, std::uint32_t a, std::uint32_t b, double g[8]) const {
    std::uint64_t w[4];
    if (!gaussian_) {  // uniform in (-sqrt 3, sqrt 3): variance 1, from call 0 alone
      words_of_call(step, a, b, 0, w);
      for (int k = 0; k < 8; ++k) g[k] = uniform16(w[k / 4], k % 4);
      return;
    }
    words(step, a, b, w);
    std::uint32_t u[8];
    for (int k = 0; k < 4; ++k) {
      u[2 * k] = static_cast<std::uint32_t>(w[k]);
      u[2 * k + 1] = static_cast<std::uint32_t>(w[k] >> 32);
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
