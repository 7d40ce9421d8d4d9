#pragma once
// Compaction of a chunk's listed pairs to those inside the cutoff, carrying their per-pair values
// along, so that the pass's later loops read them contiguously instead of gathering them through
// the pair index. AVX-512 compresses eight pairs at a time; the scalar path is the same copy.
#include <cstdint>

#if defined(__AVX512F__) && defined(__AVX512VL__)
#include <immintrin.h>
#endif

namespace thicken {

// Keeps pairs k < count with r2[k] < cut2, in ascending k: k into ck[m], src_d[a][k] into
// dst_d[a][m], src_i[a][k] into dst_i[a][m]. Writes before[b] = kept pairs in [0, 8 b) and mask[b] =
// which of block b's eight pairs were kept (bit l for pair 8 b + l), for b <= count / 8, so that
// kept_before() answers "how many kept pairs precede pair k". Returns the number kept.
// Destinations must have room for count + 8 values (whole vectors are stored).
template <int D, int I>
inline std::int32_t compact_in_cutoff(const double* __restrict r2, double cut2, std::int32_t count,
                                      const double* const (&src_d)[D], double* const (&dst_d)[D],
                                      const std::int32_t* const (&src_i)[I], std::int32_t* const (&dst_i)[I],
                                      std::int32_t* __restrict ck, std::int32_t* __restrict before,
                                      std::uint8_t* __restrict mask) {
  std::int32_t kept = 0;
#if defined(__AVX512F__) && defined(__AVX512VL__)
  const __m256i iota = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  const __m512d cut = _mm512_set1_pd(cut2);
  std::int32_t b = 0;
  for (std::int32_t k0 = 0; k0 < count; k0 += 8, ++b) {
    const std::int32_t left = count - k0;
    const __mmask8 live = left >= 8 ? 0xFF : static_cast<__mmask8>((1u << left) - 1);
    const __mmask8 keep = _mm512_mask_cmp_pd_mask(live, _mm512_maskz_loadu_pd(live, r2 + k0), cut, _CMP_LT_OQ);
    before[b] = kept, mask[b] = keep;
    for (int a = 0; a < D; ++a)
      _mm512_storeu_pd(dst_d[a] + kept, _mm512_maskz_compress_pd(keep, _mm512_maskz_loadu_pd(live, src_d[a] + k0)));
    for (int a = 0; a < I; ++a)
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(dst_i[a] + kept),
                          _mm256_maskz_compress_epi32(keep, _mm256_maskz_loadu_epi32(live, src_i[a] + k0)));
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(ck + kept),
                        _mm256_maskz_compress_epi32(keep, _mm256_add_epi32(iota, _mm256_set1_epi32(k0))));
    kept += __builtin_popcount(keep);
  }
  if (count % 8 == 0) before[count / 8] = kept, mask[count / 8] = 0;
#else
  for (std::int32_t k = 0; k < count; ++k) {
    if (k % 8 == 0) before[k / 8] = kept, mask[k / 8] = 0;
    const bool in = r2[k] < cut2;
    for (int a = 0; a < D; ++a) dst_d[a][kept] = src_d[a][k];
    for (int a = 0; a < I; ++a) dst_i[a][kept] = src_i[a][k];
    ck[kept] = k;
    mask[k / 8] |= static_cast<std::uint8_t>(in) << (k % 8);
    kept += in;
  }
  if (count % 8 == 0) before[count / 8] = kept, mask[count / 8] = 0;
#endif
  return kept;
}

// The indices m < count with v[m] > 0, ascending, into out; returns how many. out must have room for
// count + 8 values (whole vectors are stored). The pass's contacts: a few per cent of its pairs.
inline std::int32_t indices_of_positive(const double* __restrict v, std::int32_t count, std::int32_t* __restrict out) {
  std::int32_t kept = 0;
#if defined(__AVX512F__) && defined(__AVX512VL__)
  const __m256i iota = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  for (std::int32_t m0 = 0; m0 < count; m0 += 8) {
    const std::int32_t left = count - m0;
    const __mmask8 live = left >= 8 ? 0xFF : static_cast<__mmask8>((1u << left) - 1);
    const __mmask8 keep = _mm512_mask_cmp_pd_mask(live, _mm512_maskz_loadu_pd(live, v + m0), _mm512_setzero_pd(), _CMP_GT_OQ);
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

// Kept pairs before pair k (k <= count), from compact_in_cutoff's before[] and mask[].
inline std::int32_t kept_before(const std::int32_t* before, const std::uint8_t* mask, std::int32_t k) {
  return before[k / 8] + __builtin_popcount(mask[k / 8] & ((1u << (k % 8)) - 1));
}

}  // namespace thicken
