#pragma once
// Copies per-particle values to per-pair arrays when the pairs' first particles are sorted:
// out_a[m] = a[row[m]] for non-decreasing row[]. The pair pass reads its i-particles this way.
// Eight consecutive pairs of a chunk nearly always belong to fewer than eight consecutive rows, so
// one contiguous load of those rows and a lane permute replace eight indexed loads (a gather costs
// twice as much on this project's Zen 5: bench_engine's BM_ReadJ). Pure data movement: the same
// values on every path.
#include <cstdint>

#if defined(__AVX512F__)
#include <immintrin.h>
#endif

namespace thicken {

// GCC 12 warns inside its own AVX-512 headers (_mm512_undefined_pd) where these are inlined: a false positive.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

// For each of the `arrays` sources src[a] (each of n values): dst[a][m] = src[a][row[m]], m < count.
// dst arrays must have room for count rounded up to a multiple of 8 (whole vectors are stored).
template <int Arrays>
inline void expand_rows(const double* const (&src)[Arrays], const std::int32_t* __restrict row, std::int32_t count,
                        std::int64_t n, double* const (&dst)[Arrays]) {
#if defined(__AVX512F__)
  for (std::int32_t m0 = 0; m0 < count; m0 += 8) {
    const std::int32_t left = count - m0;
    const __mmask8 live = left >= 8 ? 0xFF : static_cast<__mmask8>((1u << left) - 1);
    const __m256i rows = _mm256_maskz_loadu_epi32(live, row + m0);
    const std::int32_t r0 = row[m0], rl = row[m0 + (left >= 8 ? 7 : left - 1)];
    if (rl - r0 < 8) {  // one load of rows r0 .. r0+7 (masked at the end of the arrays), permuted
      const __m512i lane = _mm512_cvtepi32_epi64(_mm256_sub_epi32(rows, _mm256_set1_epi32(r0)));
      const std::int64_t avail = n - r0;
      const __mmask8 inside = avail >= 8 ? 0xFF : static_cast<__mmask8>((1u << avail) - 1);
      for (int a = 0; a < Arrays; ++a)
        _mm512_storeu_pd(dst[a] + m0, _mm512_permutexvar_pd(lane, _mm512_maskz_loadu_pd(inside, src[a] + r0)));
    } else {  // rows without pairs in between: eight loads into one vector (a gather costs twice as
              // much on Zen 5, and a plain scalar copy measured slower still)
      alignas(32) std::int32_t r[8];
      _mm256_store_si256(reinterpret_cast<__m256i*>(r), rows);  // row 0 in the lanes past count
      for (int a = 0; a < Arrays; ++a) {
        const double* v = src[a];
        _mm512_storeu_pd(dst[a] + m0,
                         _mm512_set_pd(v[r[7]], v[r[6]], v[r[5]], v[r[4]], v[r[3]], v[r[2]], v[r[1]], v[r[0]]));
      }
    }
  }
#else
  (void)n;
  for (int a = 0; a < Arrays; ++a)
    for (std::int32_t m = 0; m < count; ++m) dst[a][m] = src[a][row[m]];
#endif
}

#pragma GCC diagnostic pop

}  // namespace thicken
