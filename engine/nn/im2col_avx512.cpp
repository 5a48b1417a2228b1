// SPDX-License-Identifier: Apache-2.0
#include "nn/im2col_avx512.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#if defined(__x86_64__)
#include <immintrin.h>
#define CALLIGRAPHY_UNFOLD_AVX512 1
#define CALLIGRAPHY_AVX512_TARGET __attribute__((target("avx512f")))
#endif

namespace calligraphy::nn::avx512 {

namespace {

// A padded map: the rows and columns the kernel reaches, 32 floats a row, the padding zero.
constexpr int kRowFloats = 32;

struct PaddedLayout {
    int rows;                   // (outHeight − 1)·stride + kernel
    int reached;                // columns the kernel reaches: (outWidth − 1)·stride + kernel
    int heldRows, heldColumns;  // of the map, at (pad, pad)

    explicit PaddedLayout(const ConvGeometry& g)
        : rows((g.outHeight - 1) * g.stride + g.kernel),
          reached((g.outWidth - 1) * g.stride + g.kernel),
          heldRows(std::max(0, std::min(g.height, rows - g.pad))),
          heldColumns(std::max(0, std::min(g.width, reached - g.pad))) {}

    std::size_t floats() const { return static_cast<std::size_t>(rows) * kRowFloats; }
};

// One buffer a thread, 64-byte aligned for the row loads.
float* paddedBuffer(std::size_t floats) {
    struct Buffer {
        float* data = nullptr;
        std::size_t size = 0;
        ~Buffer() { std::free(data); }
    };
    static thread_local Buffer buffer;
    if (buffer.size < floats) {
        std::free(buffer.data);
        buffer.size = (floats + 15) / 16 * 16;
        buffer.data = static_cast<float*>(std::aligned_alloc(64, sizeof(float) * buffer.size));
    }
    return buffer.data;
}

}  // namespace

#ifdef CALLIGRAPHY_UNFOLD_AVX512

namespace {

CALLIGRAPHY_AVX512_TARGET inline __mmask16 firstLanes(int count) {
    return static_cast<__mmask16>((1u << count) - 1u);
}

}  // namespace

bool fits(const ConvGeometry& g) {
    static const bool cpu = __builtin_cpu_supports("avx512f");
    const PaddedLayout layout(g);
    return cpu && g.outWidth <= 16 && layout.reached <= kRowFloats && g.pad < layout.reached &&
           g.pad < layout.rows;
}

CALLIGRAPHY_AVX512_TARGET void unfoldImage(const float* image, const ConvGeometry& g, float* cols,
                                           std::size_t columns) {
    const PaddedLayout layout(g);
    float* padded = paddedBuffer(layout.floats());
    std::fill_n(padded, layout.floats(), 0.0f);  // the held positions are the same each channel
    const std::size_t mapSize = static_cast<std::size_t>(g.height) * g.width;
    const __mmask16 outRow = firstLanes(g.outWidth);
    __m512i pick[kRowFloats];  // per kx: lane ox takes padded column ox·s + kx
    for (int kx = 0; kx < g.kernel; ++kx) {
        alignas(64) std::array<int, 16> index{};
        for (int ox = 0; ox < g.outWidth; ++ox) {
            index[static_cast<std::size_t>(ox)] = ox * g.stride + kx;
        }
        pick[kx] = _mm512_load_si512(index.data());
    }
    for (int c = 0; c < g.channels; ++c) {
        const float* map = image + c * mapSize;
        for (int y = 0; y < layout.heldRows; ++y) {
            std::memcpy(padded + (y + g.pad) * kRowFloats + g.pad, map + y * g.width,
                        sizeof(float) * static_cast<std::size_t>(layout.heldColumns));
        }
        for (int ky = 0; ky < g.kernel; ++ky) {
            for (int kx = 0; kx < g.kernel; ++kx) {
                float* out = cols + (static_cast<std::size_t>(c) * g.kernel * g.kernel +
                                     static_cast<std::size_t>(ky * g.kernel + kx)) *
                                        columns;
                const __m512i index = pick[kx];
                for (int oy = 0; oy < g.outHeight; ++oy) {
                    const float* row = padded + (oy * g.stride + ky) * kRowFloats;
                    const __m512 picked = _mm512_permutex2var_ps(_mm512_load_ps(row), index,
                                                                 _mm512_load_ps(row + 16));
                    _mm512_mask_storeu_ps(out + oy * g.outWidth, outRow, picked);
                }
            }
        }
    }
}

CALLIGRAPHY_AVX512_TARGET void foldMap(const float* cols, const ConvGeometry& g,
                                       std::size_t columns, float* map) {
    const PaddedLayout layout(g);
    float* padded = paddedBuffer(layout.floats());
    std::fill_n(padded, layout.floats(), 0.0f);  // what lands in the padding is dropped
    for (int y = 0; y < layout.heldRows; ++y) {
        std::memcpy(padded + (y + g.pad) * kRowFloats + g.pad, map + y * g.width,
                    sizeof(float) * static_cast<std::size_t>(layout.heldColumns));
    }
    const __mmask16 outRow = firstLanes(g.outWidth);
    // Per kx: padded column j takes entry (j − kx)/s where that is a whole ox in range.
    __m512i spreadLow[kRowFloats], spreadHigh[kRowFloats];
    __mmask16 takesLow[kRowFloats], takesHigh[kRowFloats];
    for (int kx = 0; kx < g.kernel; ++kx) {
        alignas(64) std::array<int, kRowFloats> index{};
        std::uint32_t takes = 0;
        for (int ox = 0; ox < g.outWidth; ++ox) {
            const int j = ox * g.stride + kx;
            index[static_cast<std::size_t>(j)] = ox;
            takes |= 1u << j;
        }
        const std::size_t k = static_cast<std::size_t>(kx);
        spreadLow[k] = _mm512_load_si512(index.data());
        spreadHigh[k] = _mm512_load_si512(index.data() + 16);
        takesLow[k] = static_cast<__mmask16>(takes & 0xFFFFu);
        takesHigh[k] = static_cast<__mmask16>(takes >> 16);
    }
    // ky, then the row, then kx: each position adds its entries in ascending kernel offset
    // ky·K + kx (a position's row meets a given ky at one oy only), as the scatter would.
    for (int ky = 0; ky < g.kernel; ++ky) {
        for (int oy = 0; oy < g.outHeight; ++oy) {
            float* row = padded + (oy * g.stride + ky) * kRowFloats;
            __m512 low = _mm512_load_ps(row), high = _mm512_load_ps(row + 16);
            for (int kx = 0; kx < g.kernel; ++kx) {
                const std::size_t k = static_cast<std::size_t>(kx);
                const __m512 entries = _mm512_maskz_loadu_ps(
                    outRow, cols + static_cast<std::size_t>(ky * g.kernel + kx) * columns +
                                static_cast<std::size_t>(oy) * g.outWidth);
                low = _mm512_mask_add_ps(
                    low, takesLow[k], low,
                    _mm512_maskz_permutexvar_ps(takesLow[k], spreadLow[k], entries));
                high = _mm512_mask_add_ps(
                    high, takesHigh[k], high,
                    _mm512_maskz_permutexvar_ps(takesHigh[k], spreadHigh[k], entries));
            }
            _mm512_store_ps(row, low);
            _mm512_store_ps(row + 16, high);
        }
    }
    for (int y = 0; y < layout.heldRows; ++y) {
        std::memcpy(map + y * g.width, padded + (y + g.pad) * kRowFloats + g.pad,
                    sizeof(float) * static_cast<std::size_t>(layout.heldColumns));
    }
}

#else

bool fits(const ConvGeometry&) {
    return false;
}

void unfoldImage(const float*, const ConvGeometry&, float*, std::size_t) {}

void foldMap(const float*, const ConvGeometry&, std::size_t, float*) {}

#endif

}  // namespace calligraphy::nn::avx512
