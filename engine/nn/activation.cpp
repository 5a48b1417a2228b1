// SPDX-License-Identifier: Apache-2.0
#include "nn/activation.h"

#include <immintrin.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "core/parallel.h"

namespace calligraphy::nn {

namespace {

// e^t = 2^n · e^r with n = round(t / ln 2) and |r| ≤ ln 2 / 2, ln 2 split in two so that r is
// exact; e^r by its Taylor series to r⁷ (the next term is below 6·10⁻⁹ relative). t is first
// clamped to ±87, where the sigmoid is 1 or within 2·10⁻³⁸ of 0.
constexpr float kLimit = 87.0f;
constexpr float kLog2e = 1.44269504088896341f;
constexpr float kLn2High = 0.693145751953125f;  // 12 significant bits: n · kLn2High is exact
constexpr float kLn2Low = 1.42860682030941723e-6f;
constexpr float kTaylor[8] = {1.0f,      1.0f,       0.5f,       1.0f / 6,
                              1.0f / 24, 1.0f / 120, 1.0f / 720, 1.0f / 5040};

}  // namespace

float portableSigmoid(float x) {
    // As the vector path's max and min, which give their second operand for a NaN.
    float t = -x;
    t = t > -kLimit ? t : -kLimit;
    t = t < kLimit ? t : kLimit;
    const float n = std::nearbyint(t * kLog2e);
    const float r = std::fma(-n, kLn2Low, std::fma(-n, kLn2High, t));
    float p = kTaylor[7];
    for (int k = 6; k >= 0; --k) {
        p = std::fma(p, r, kTaylor[k]);
    }
    return 1.0f / (1.0f + std::ldexp(p, static_cast<int>(n)));
}

namespace {

__attribute__((target("avx512f"))) void sigmoidAvx512(const float* in, float* out,
                                                      std::size_t count) {
    const __m512 limit = _mm512_set1_ps(kLimit), negativeLimit = _mm512_set1_ps(-kLimit);
    const __m512 one = _mm512_set1_ps(1.0f);
    constexpr __mmask16 kAll = 0xFFFF;
    for (std::size_t i = 0; i < count; i += 16) {
        const __mmask16 mask =
            count - i >= 16 ? __mmask16{0xFFFF} : static_cast<__mmask16>((1u << (count - i)) - 1u);
        const __m512 x = _mm512_maskz_loadu_ps(mask, in + i);
        const __m512 negated = _mm512_castsi512_ps(  // −x: the sign bit flipped
            _mm512_xor_si512(_mm512_castps_si512(x), _mm512_set1_epi32(INT32_MIN)));
        // The zero-masked forms throughout: GCC 12's unmasked ones start from an undefined
        // register, which -Wmaybe-uninitialized reports.
        const __m512 t =
            _mm512_maskz_min_ps(kAll, _mm512_maskz_max_ps(kAll, negated, negativeLimit), limit);
        const __m512 n = _mm512_maskz_roundscale_ps(kAll, _mm512_mul_ps(t, _mm512_set1_ps(kLog2e)),
                                                    _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC);
        __m512 r = _mm512_fnmadd_ps(n, _mm512_set1_ps(kLn2High), t);
        r = _mm512_fnmadd_ps(n, _mm512_set1_ps(kLn2Low), r);
        __m512 p = _mm512_set1_ps(kTaylor[7]);
        for (int k = 6; k >= 0; --k) {
            p = _mm512_fmadd_ps(p, r, _mm512_set1_ps(kTaylor[k]));
        }
        const __m512 e = _mm512_maskz_scalef_ps(kAll, p, n);
        _mm512_mask_storeu_ps(out + i, mask, _mm512_div_ps(one, _mm512_add_ps(one, e)));
    }
}

bool hasAvx512() {
    static const bool supported = __builtin_cpu_supports("avx512f");
    return supported;
}

}  // namespace

void activate(Activation activation, const float* in, float* out, std::size_t count) {
    switch (activation) {
        case Activation::None:
            if (in != out) {
                std::copy(in, in + count, out);
            }
            return;
        case Activation::Relu:
            for (std::size_t i = 0; i < count; ++i) {
                out[i] = in[i] > 0.0f ? in[i] : 0.0f;
            }
            return;
        case Activation::Sigmoid:
            if (hasAvx512()) {
                sigmoidAvx512(in, out, count);
                return;
            }
            for (std::size_t i = 0; i < count; ++i) {
                out[i] = portableSigmoid(in[i]);
            }
            return;
    }
}

void activateInParallel(Activation activation, const float* in, float* out, std::size_t count) {
    if (activation == Activation::None && in == out) {
        return;
    }
    // Fixed blocks: elementwise, so the result does not depend on the thread count anyway.
    constexpr std::size_t kBlock = std::size_t{1} << 15;
    parallelFor((count + kBlock - 1) / kBlock,
                [&](std::size_t block) {
                    const std::size_t first = block * kBlock;
                    activate(activation, in + first, out + first, std::min(kBlock, count - first));
                },
                kBlock);
}

}  // namespace calligraphy::nn
