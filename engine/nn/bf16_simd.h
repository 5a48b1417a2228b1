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

}  // namespace calligraphy::nn::bf16::simd
