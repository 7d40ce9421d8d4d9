#pragma once
// The pass's contacts (a few per cent of a chunk's pairs) picked out of the chunk, so that the
// contact loop runs only over them. AVX-512 compresses eight indices at a time; the scalar path
// gives the same list.
#include <cstdint>

#if defined(__AVX512F__) && defined(__AVX512VL__)
#include <immintrin.h>
#endif

namespace thicken {

// The indices m < count with v[m] > 0, ascending, into out; returns how many. out must have room for
// count + 8 values (whole vectors are stored). The pass's contacts: a few per cent of its pairs.
inline std::int32_t indices_of_positive(const double* __restrict v, std::int32_t count, std::int32_t* __restrict out) {
  std::int32_t kept = 0;
#if defined(__AVX512F__) && defined(__AVX512VL__)
  const __m256i iota = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  for (std::int32_t m0 = 0; m0 < count; m0 += 8) {
    const std::int32_t left = count - m0;
    const __mmask8 live = left >= 8 ? 0xFF : static_cast<__mmask8>((1u << left) - 1);
    const __mmask8 keep =
        _mm512_mask_cmp_pd_mask(live, _mm512_maskz_loadu_pd(live, v + m0), _mm512_setzero_pd(), _CMP_GT_OQ);
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(out + kept),
                        _mm256_maskz_compress_epi32(keep, _mm256_add_epi32(iota, _mm256_set1_epi32(m0))));
    kept += __builtin_popcount(keep);
  }
#else
  for (std::int32_t m = 0; m < count; ++m) {
    out[kept] = m;
    kept += v[m] > 0;
  }
#endif
  return kept;
}

}  // namespace thicken
