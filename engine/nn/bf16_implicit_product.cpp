#include "nn/bf16_implicit_product.h"

#include <algorithm>
#include <array>

#include "core/parallel.h"
#include "nn/bf16_gemm.h"
#include "nn/bf16_simd.h"

namespace calligraphy::nn::bf16::implicit {

namespace {

using simd::kHalf;
using simd::laneMask;

constexpr int kRowTile = 8;  // output positions per kernel call: 2 × 8 accumulators of the 32

CALLIGRAPHY_BF16_TARGET void padImage(const float* image, int inHeight, int inWidth,
                                      const PaddedLayout& layout, std::uint32_t* words) {
    std::fill_n(words, layout.words(), 0u);
    const std::size_t mapSize = static_cast<std::size_t>(inHeight) * inWidth;
    const int heldRows = std::max(0, std::min(inHeight, layout.height - layout.border));
    const int heldColumns = std::max(0, std::min(inWidth, layout.width - layout.border));
    for (int y = 0; y < heldRows; ++y) {
        for (int pair = 0; pair < layout.pairs(); ++pair) {
            const float* even = image + 2 * static_cast<std::size_t>(pair) * mapSize +
                                static_cast<std::size_t>(y) * inWidth;
            std::uint32_t* line = words + layout.at(y + layout.border, pair, layout.border);
            for (int x = 0; x < heldColumns; x += kHalf) {
                const __mmask16 mask = laneMask(heldColumns - x);
                _mm512_mask_storeu_epi32(
                    line + x, mask,
                    simd::interleavedWords(_mm512_maskz_loadu_ps(mask, even + x),
                                           _mm512_maskz_loadu_ps(mask, even + mapSize + x)));
            }
        }
    }
}

struct TileRows {
    const std::uint32_t* start[kRowTile];
    float* output[kRowTile];
};

// `Rows` output positions × one panel of 32 output channels (`lanes` of each half real).
template <int Rows>
CALLIGRAPHY_BF16_TARGET void tile(const Product& product, const TileRows& rows,
                                  const std::uint32_t* panel, int channel,
                                  const __mmask16 (&lanes)[2]) {
    __m512 acc[Rows][2];
#pragma GCC unroll 8
    for (int r = 0; r < Rows; ++r) {
        acc[r][0] = _mm512_setzero_ps();
        acc[r][1] = _mm512_setzero_ps();
    }
    const int segments = static_cast<int>(product.segmentStart.size());
    for (int s = 0; s < segments; ++s) {
        const std::uint32_t* a[Rows];
#pragma GCC unroll 8
        for (int r = 0; r < Rows; ++r) {
            a[r] = rows.start[r] + product.segmentStart[static_cast<std::size_t>(s)];
        }
        for (int p = 0; p < product.segmentPairs; ++p) {
            const __m512bh b0 = reinterpret_cast<__m512bh>(_mm512_loadu_si512(panel));
            const __m512bh b1 = reinterpret_cast<__m512bh>(_mm512_loadu_si512(panel + kHalf));
            panel += kPanelColumns;
            const int at = p * product.pairStride;
#pragma GCC unroll 8
            for (int r = 0; r < Rows; ++r) {
                const __m512bh word =
                    reinterpret_cast<__m512bh>(_mm512_set1_epi32(static_cast<int>(a[r][at])));
                acc[r][0] = _mm512_dpbf16_ps(acc[r][0], word, b0);
                acc[r][1] = _mm512_dpbf16_ps(acc[r][1], word, b1);
            }
        }
    }
    // Lane j of half h is output channel `channel + 16h + j`, outputStride floats apart.
    alignas(64) std::array<int, kHalf> stride{};
    for (int j = 0; j < kHalf; ++j) {
        stride[static_cast<std::size_t>(j)] = j * product.outputStride;
    }
    const __m512i index = _mm512_load_si512(stride.data());
    __m512 biases[2];
    for (int h = 0; h < 2; ++h) {
        biases[h] = _mm512_maskz_loadu_ps(lanes[h], product.bias + channel + h * kHalf);
    }
#pragma GCC unroll 8
    for (int r = 0; r < Rows; ++r) {
#pragma GCC unroll 2
        for (int h = 0; h < 2; ++h) {
            __m512 value = _mm512_add_ps(acc[r][h], biases[h]);
            if (product.relu) {  // zero-masked: GCC 12's plain max trips -Wmaybe-uninitialized
                value = _mm512_maskz_max_ps(0xFFFF, value, _mm512_setzero_ps());
            }
            float* base = rows.output[r] +
                          static_cast<std::ptrdiff_t>(channel + h * kHalf) * product.outputStride;
            _mm512_mask_i32scatter_ps(base, lanes[h], index, value, 4);
        }
    }
}

using TileKernel = void (*)(const Product&, const TileRows&, const std::uint32_t*, int,
                            const __mmask16 (&)[2]);

TileKernel tileKernel(int rows) {
    static const TileKernel kernels[kRowTile] = {tile<1>, tile<2>, tile<3>, tile<4>,
                                                 tile<5>, tile<6>, tile<7>, tile<8>};
    return kernels[rows - 1];
}

}  // namespace

const std::uint32_t* padImages(const float* input, int batch, int inHeight, int inWidth,
                               const PaddedLayout& layout) {
    static thread_local WordBuffer buffer;
    buffer.resize(layout.words() * static_cast<std::size_t>(batch));
    // By pointer: named inside the parallel loop, the thread_local would be each thread's own.
    std::uint32_t* const images = buffer.data();
    const std::size_t imageSize = static_cast<std::size_t>(layout.channels) * inHeight * inWidth;
    parallelFor(
        static_cast<std::size_t>(batch),
        [&](std::size_t n) {
            padImage(input + n * imageSize, inHeight, inWidth, layout, images + n * layout.words());
        },
        imageSize);
    return images;
}

void run(const Product& product, int positions, const PositionAt& at) {
    const int tiles = (positions + kRowTile - 1) / kRowTile;
    const int panels = (product.outputs + kPanelColumns - 1) / kPanelColumns;
    const std::size_t pairs = product.segmentStart.size() * product.segmentPairs;
    // About four blocks of tiles keep two cores busy; the cut depends on the shape alone.
    const int tilesPerBlock = std::max(1, (tiles + 3) / 4);
    const int blocks = (tiles + tilesPerBlock - 1) / tilesPerBlock;
    parallelFor(
        static_cast<std::size_t>(blocks),
        [&](std::size_t block) {
            const int firstTile = static_cast<int>(block) * tilesPerBlock;
            const int endTile = std::min(tiles, firstTile + tilesPerBlock);
            for (int t = firstTile; t < endTile; ++t) {
                const int first = t * kRowTile, count = std::min(kRowTile, positions - first);
                TileRows rows{};
                for (int r = 0; r < count; ++r) {
                    at(first + r, rows.start[r], rows.output[r]);
                }
                for (int q = 0; q < panels; ++q) {
                    const int channel = q * kPanelColumns;
                    const __mmask16 lanes[2] = {laneMask(product.outputs - channel),
                                                laneMask(product.outputs - channel - kHalf)};
                    tileKernel(count)(
                        product, rows,
                        product.filters + static_cast<std::size_t>(q) * pairs * kPanelColumns,
                        channel, lanes);
                }
            }
        },
        static_cast<std::size_t>(tilesPerBlock) * kRowTile * pairs * product.outputs);
}

}  // namespace calligraphy::nn::bf16::implicit
