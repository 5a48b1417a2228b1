#include "nn/bf16_unfold.h"

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstring>

#include "core/parallel.h"
#include "nn/bf16_simd.h"
#include "nn/im2col_avx512.h"

namespace calligraphy::nn::bf16 {

namespace {

constexpr int kMaxPaddedRows = 64;  // a padded map's rows, one register each

__mmask16 lanes(int first, int end) {  // lanes first … end − 1
    return static_cast<__mmask16>(((1u << end) - 1u) & ~((1u << first) - 1u));
}

// `count` (≤ 16) words of one pair row, for columns column … column + count − 1: they cross
// into the next panel where the column passes a multiple of 32.
CALLIGRAPHY_BF16_TARGET inline void storeWords(std::uint32_t* packed, int pairs, int pair,
                                               std::size_t column, int count, __m512i words) {
    const std::size_t panel = column / kPanelColumns;
    const int lane = static_cast<int>(column % kPanelColumns);
    const int here = std::min(count, kPanelColumns - lane);
    std::uint32_t* at = packed + (panel * pairs + pair) * kPanelColumns + lane;
    _mm512_mask_storeu_epi32(at, lanes(0, here), words);
    if (here < count) {  // lane `here` goes to the next panel's first column
        std::uint32_t* next = packed + ((panel + 1) * pairs + pair) * kPanelColumns;
        _mm512_mask_storeu_epi32(next - here, lanes(here, count), words);
    }
}

// One image's columns, from `firstColumn` on.
CALLIGRAPHY_BF16_TARGET void unfoldImage(const float* image, const ConvGeometry& g,
                                         std::size_t firstColumn, int pairs,
                                         std::uint32_t* packed) {
    const avx512::PaddedLayout layout(g);
    const std::size_t mapSize = static_cast<std::size_t>(g.height) * g.width;
    // Per pair of kernel columns (kx, kx + 1), kx even: lane ox takes word (ox·s + kx) / 2 of
    // the row, the bf16 values at ox·s + kx and the one after it.
    __m512i pick[avx512::kRowFloats / 2];
    for (int kx = 0; kx < g.kernel; kx += 2) {
        alignas(64) std::array<int, 16> index{};
        for (int ox = 0; ox < g.outWidth; ++ox) {
            index[static_cast<std::size_t>(ox)] = (ox * g.stride + kx) / 2;
        }
        pick[kx / 2] = _mm512_load_si512(index.data());
    }
    __m512i rows[kMaxPaddedRows];
    alignas(64) float row[avx512::kRowFloats] = {};
    for (int c = 0; c < g.channels; ++c) {
        const float* map = image + c * mapSize;
        for (int y = 0; y < layout.rows; ++y) {
            const int mapRow = y - g.pad;
            if (mapRow >= 0 && mapRow < layout.heldRows) {
                std::memcpy(row + g.pad, map + static_cast<std::size_t>(mapRow) * g.width,
                            sizeof(float) * static_cast<std::size_t>(layout.heldColumns));
                // cvtne2ps puts its second operand first: bf16 values in row order.
                rows[y] = reinterpret_cast<__m512i>(
                    _mm512_cvtne2ps_pbh(_mm512_load_ps(row + 16), _mm512_load_ps(row)));
            } else {
                rows[y] = _mm512_setzero_si512();
            }
        }
        for (int ky = 0; ky < g.kernel; ++ky) {
            for (int kx = 0; kx < g.kernel; kx += 2) {
                const int pair = ((c * g.kernel + ky) * g.kernel + kx) / 2;
                for (int oy = 0; oy < g.outHeight; ++oy) {
                    // Zero-masked: GCC 12 cannot see that the row was set (every one is).
                    const __m512i words = _mm512_maskz_permutexvar_epi32(0xFFFF, pick[kx / 2],
                                                                         rows[oy * g.stride + ky]);
                    storeWords(packed, pairs, pair,
                               firstColumn + static_cast<std::size_t>(oy) * g.outWidth, g.outWidth,
                               words);
                }
            }
        }
    }
}

}  // namespace

bool unfoldsToPanels(const ConvGeometry& g) {
    return cpuSupported() && avx512::fits(g) && g.kernel % 2 == 0 && g.stride % 2 == 0 &&
           avx512::PaddedLayout(g).rows <= kMaxPaddedRows;
}

void unfoldToPanels(const float* input, int batch, const ConvGeometry& g, WordBuffer& packed) {
    const std::size_t spatial = static_cast<std::size_t>(g.outHeight) * g.outWidth;
    const std::size_t columns = static_cast<std::size_t>(batch) * spatial;
    const std::size_t mapSize = static_cast<std::size_t>(g.height) * g.width;
    const int pairs = g.channels * g.kernel * g.kernel / 2;
    const std::size_t panels = (columns + kPanelColumns - 1) / kPanelColumns;
    packed.resize(panels * pairs * kPanelColumns);
    // The last panel's columns past the batch are zero, as packPanels leaves them.
    const std::size_t used = columns - (panels - 1) * kPanelColumns;
    for (int pair = 0; pair < pairs; ++pair) {
        std::fill(packed.begin() + static_cast<std::ptrdiff_t>(
                                       ((panels - 1) * pairs + pair) * kPanelColumns + used),
                  packed.begin() + static_cast<std::ptrdiff_t>(((panels - 1) * pairs + pair + 1) *
                                                               kPanelColumns),
                  0u);
    }
    // Images are independent (each writes its own columns' words).
    parallelFor(
        static_cast<std::size_t>(batch),
        [&](std::size_t n) {
            unfoldImage(input + n * g.channels * mapSize, g, n * spatial, pairs, packed.data());
        },
        static_cast<std::size_t>(g.channels) * g.kernel * g.kernel * spatial);
}

}  // namespace calligraphy::nn::bf16
