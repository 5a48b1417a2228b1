// SPDX-License-Identifier: Apache-2.0
#include "nn/bf16_implicit_product.h"

#include <algorithm>
#include <array>
#include <cstdint>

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

// Where a tile's rows land, as runs of rows whose outputs lie `step` floats apart: a
// convolution's positions are consecutive within an image (step 1), a transposed convolution's
// phase takes every stride-th (step 2 for the auto-encoder's decoder). The kernel stores each
// run of each channel with one masked store: a scatter per row, which this replaced, took
// about 70 cycles for 16 lanes here — a fifth of the middle layers' time. Any layout works
// (at worst, runs of one row).
struct TileRuns {
    int step = 1;  ///< 1 or 2
    int count = 0;
    std::uintptr_t origin[kRowTile];  ///< where the run's row 0 would land (may precede it)
    __mmask16 lanes[kRowTile];        ///< the lanes of the run's rows, rows spread by `step`
};

struct TileRows {
    const std::uint32_t* start[kRowTile];
    float* output[kRowTile];
    TileRuns runs;
};

TileRuns findRuns(float* const (&output)[kRowTile], int count) {
    TileRuns runs;
    for (int r = 1; r < count; ++r) {
        const std::ptrdiff_t step = output[r] - output[r - 1];
        if (step == 1 || step == 2) {
            runs.step = static_cast<int>(step);
            break;
        }
    }
    for (int r = 0; r < count; ++r) {
        if (r == 0 || output[r] - output[r - 1] != runs.step) {
            // As an address, not a pointer: it may lie before the output's first element.
            runs.origin[runs.count] = reinterpret_cast<std::uintptr_t>(output[r]) -
                                      static_cast<std::uintptr_t>(r * runs.step) * sizeof(float);
            runs.lanes[runs.count] = 0;
            ++runs.count;
        }
        runs.lanes[runs.count - 1] =
            static_cast<__mmask16>(runs.lanes[runs.count - 1] | (1u << (r * runs.step)));
    }
    return runs;
}

// Stores the 8 rows × 16 channels `values` (row r: position r, lane j: channel firstChannel + j,
// `channels` lanes real) run by run.
CALLIGRAPHY_BF16_TARGET inline void storeRuns(const TileRuns& runs,
                                              const __m512 (&values)[kRowTile],
                                              std::ptrdiff_t firstChannel, __mmask16 channels,
                                              int outputStride) {
    __m512 columns[kRowTile];
    simd::transposeRows(values, columns);
    // Step 2: lane 2r ← row r of the pair's low or high column.
    const __m512i spread[2] = {
        _mm512_setr_epi32(0, 0, 1, 0, 2, 0, 3, 0, 4, 0, 5, 0, 6, 0, 7, 0),
        _mm512_setr_epi32(8, 0, 9, 0, 10, 0, 11, 0, 12, 0, 13, 0, 14, 0, 15, 0)};
#pragma GCC unroll 16
    for (int j = 0; j < kHalf; ++j) {
        if (((channels >> j) & 1u) == 0) {
            continue;
        }
        const __m512 pair = columns[j / 8 * 4 + j % 4];
        const bool high = j % 8 >= 4;
        // Channel j's rows r at lane r·step.
        const __m512 spaced = runs.step == 2
                                  ? _mm512_maskz_permutexvar_ps(0x5555, spread[high], pair)
                              : high ? _mm512_maskz_shuffle_f32x4(0xFFFF, pair, pair, 0xEE)
                                     : pair;
        const std::size_t offset =
            static_cast<std::size_t>(firstChannel + j) * static_cast<std::size_t>(outputStride);
        for (int k = 0; k < runs.count; ++k) {
            _mm512_mask_storeu_ps(reinterpret_cast<float*>(runs.origin[k]) + offset, runs.lanes[k],
                                  spaced);
        }
    }
}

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
    __m512 biases[2];
    for (int h = 0; h < 2; ++h) {
        biases[h] = _mm512_maskz_loadu_ps(lanes[h], product.bias + channel + h * kHalf);
    }
    for (int h = 0; h < 2; ++h) {
        __m512 values[kRowTile];
#pragma GCC unroll 8
        for (int r = 0; r < kRowTile; ++r) {
            values[r] = _mm512_setzero_ps();  // rows past `Rows` belong to no run
        }
#pragma GCC unroll 8
        for (int r = 0; r < Rows; ++r) {
            values[r] = _mm512_add_ps(acc[r][h], biases[h]);
            if (product.relu) {  // zero-masked: GCC 12's plain max trips -Wmaybe-uninitialized
                values[r] = _mm512_maskz_max_ps(0xFFFF, values[r], _mm512_setzero_ps());
            }
        }
        storeRuns(rows.runs, values, channel + h * kHalf, lanes[h], product.outputStride);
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
                rows.runs = findRuns(rows.output, count);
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
