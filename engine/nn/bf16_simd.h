// SPDX-License-Identifier: Apache-2.0
#pragma once

// Building blocks of the bf16 kernels (bf16_gemm.cpp, bf16_implicit_product.cpp),
// compiled for AVX512_BF16 function by function; only called where bf16::cpuSupported().

#include <immintrin.h>

#include <cstdint>

#define CALLIGRAPHY_BF16_TARGET __attribute__((target("avx512f,avx512bw,avx512vl,avx512bf16")))

namespace calligraphy::nn::bf16::simd {

inline constexpr int kHalf = 16;  ///< fp32 lanes per vector

/// The first `count` lanes (none for count ≤ 0, all 16 from 16 on).
inline __mmask16 laneMask(int count) {
    if (count >= kHalf) {
        return 0xFFFF;
    }
    return count <= 0 ? __mmask16{0} : static_cast<__mmask16>((1u << count) - 1u);
}

/// Rounds 16 + 16 floats to bf16 (to nearest even) and interleaves them into 16 words: word j
/// holds even[j] in its low half, odd[j] in its high half.
CALLIGRAPHY_BF16_TARGET inline __m512i interleavedWords(__m512 even, __m512 odd) {
    // bf16 elements 0…15 are `even`, 16…31 are `odd`; element 2j ← j, 2j + 1 ← 16 + j.
    alignas(64) static const std::uint16_t kInterleave[32] = {
        0, 16, 1, 17, 2,  18, 3,  19, 4,  20, 5,  21, 6,  22, 7,  23,
        8, 24, 9, 25, 10, 26, 11, 27, 12, 28, 13, 29, 14, 30, 15, 31};
    const __m512i both = reinterpret_cast<__m512i>(_mm512_cvtne2ps_pbh(odd, even));
    return _mm512_permutexvar_epi16(_mm512_load_si512(kInterleave), both);
}

/// Transposes 8 rows of 16 lanes into 16 columns of 8: column j (lane r = rows[r][j]) is
/// the low 8 lanes of columns[j / 8 * 4 + j % 4] for j % 8 < 4, the high 8 lanes for j % 8 ≥ 4
/// (so columns[q] holds j and j + 4). Three rounds of in-register shuffles, 24 instructions,
/// where storing the rows by scatter costs about 70 cycles each on the CPUs we run on.
CALLIGRAPHY_BF16_TARGET inline void transposeRows(const __m512 (&rows)[8], __m512 (&columns)[8]) {
    // Zero-masked forms throughout: GCC 12's plain shuffles trip -Wmaybe-uninitialized.
    // Within each 128-bit lane L: s[k] gathers rows 0–3 of column 4L + k, s[4 + k] rows 4–7.
    __m512 s[8];
    for (int half = 0; half < 2; ++half) {
        const __m512* v = rows + 4 * half;
        const __m512 t0 = _mm512_maskz_unpacklo_ps(0xFFFF, v[0], v[1]),
                     t1 = _mm512_maskz_unpackhi_ps(0xFFFF, v[0], v[1]);
        const __m512 t2 = _mm512_maskz_unpacklo_ps(0xFFFF, v[2], v[3]),
                     t3 = _mm512_maskz_unpackhi_ps(0xFFFF, v[2], v[3]);
        s[4 * half + 0] = _mm512_maskz_shuffle_ps(0xFFFF, t0, t2, 0x44);
        s[4 * half + 1] = _mm512_maskz_shuffle_ps(0xFFFF, t0, t2, 0xEE);
        s[4 * half + 2] = _mm512_maskz_shuffle_ps(0xFFFF, t1, t3, 0x44);
        s[4 * half + 3] = _mm512_maskz_shuffle_ps(0xFFFF, t1, t3, 0xEE);
    }
    // Rows 0–3 and 4–7 of one column side by side: lanes 0 and 1 (columns k, 4 + k), then
    // lanes 2 and 3 (columns 8 + k, 12 + k).
    const __m512i low = _mm512_setr_epi32(0, 1, 2, 3, 16, 17, 18, 19, 4, 5, 6, 7, 20, 21, 22, 23);
    const __m512i high =
        _mm512_setr_epi32(8, 9, 10, 11, 24, 25, 26, 27, 12, 13, 14, 15, 28, 29, 30, 31);
    for (int k = 0; k < 4; ++k) {
        columns[k] = _mm512_maskz_permutex2var_ps(0xFFFF, s[k], low, s[4 + k]);
        columns[4 + k] = _mm512_maskz_permutex2var_ps(0xFFFF, s[k], high, s[4 + k]);
    }
}

}  // namespace calligraphy::nn::bf16::simd
