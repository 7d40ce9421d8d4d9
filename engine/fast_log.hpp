#pragma once
// A branch-free natural logarithm that GCC can vectorise (std::log is a libm call, which keeps the
// lubrication loop scalar without -ffast-math). No table, no FMA, deterministic: the same bits on
// every thread and every vector width, since each lane does the same IEEE operations.
//
// x = 2^e m with m in [sqrt(1/2), sqrt(2)), f = m - 1 (exact), s = f / (2 + f), z = s^2:
//   log(m) = 2 atanh(s) = f - s (f - R),  R = 2 (z/3 + z^2/5 + z^3/7 + ...)
// (using 2 s = f - s f). |s| <= 0.1716, so z <= 0.0295 and eleven terms leave a truncation below
// 1e-17 relative; the rounding of s only enters the small correction s (f - R). Measured error
// against std::log: about 1 ulp (tests/engine/test_fast_log.cpp).
// Domain: finite x >= DBL_MIN (smaller positive x are clamped to DBL_MIN); 0, negative, Inf and NaN
// inputs give meaningless finite values, so callers must select them away (the lubrication pass
// only takes the log of xi in [delta, 1)).
#include <bit>
#include <cfloat>
#include <cstdint>

namespace thicken {

inline double log_branch_free(double x) {
  x = x < DBL_MIN ? DBL_MIN : x;
  const std::uint64_t bits = std::bit_cast<std::uint64_t>(x);
  std::int64_t e = static_cast<std::int64_t>(bits >> 52) - 1023;
  double m = std::bit_cast<double>((bits & 0x000fffffffffffffULL) | 0x3ff0000000000000ULL);  // [1, 2)
  const bool high = m > 1.4142135623730951;
  m = high ? 0.5 * m : m;
  e = high ? e + 1 : e;
  const double f = m - 1.0;
  const double s = f / (2.0 + f);
  const double z = s * s;
  double r = 2.0 / 23;
  r = r * z + 2.0 / 21;
  r = r * z + 2.0 / 19;
  r = r * z + 2.0 / 17;
  r = r * z + 2.0 / 15;
  r = r * z + 2.0 / 13;
  r = r * z + 2.0 / 11;
  r = r * z + 2.0 / 9;
  r = r * z + 2.0 / 7;
  r = r * z + 2.0 / 5;
  r = r * z + 2.0 / 3;
  r = r * z;
  const double log_m = f - s * (f - r);
  // ln 2 split so that e * kLn2Hi is exact for |e| < 2^11: the high part has 32 trailing zero bits.
  constexpr double kLn2Hi = 6.93147180369123816490e-01, kLn2Lo = 1.90821492927058770002e-10;
  const double de = static_cast<double>(e);
  return de * kLn2Hi + (de * kLn2Lo + log_m);
}

}  // namespace thicken
