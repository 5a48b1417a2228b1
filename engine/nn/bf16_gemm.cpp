// SPDX-License-Identifier: Apache-2.0
#include "nn/bf16_gemm.h"

#include <algorithm>
#include <cstddef>
#include <stdexcept>

#include "core/parallel.h"
#include "nn/bf16_simd.h"

// The kernels are compiled for AVX512_BF16 function by function (bf16_simd.h; the rest of the
// engine keeps the baseline x86-64 ISA) and only called where cpuSupported() says the CPU has it.

namespace calligraphy::nn::bf16 {

namespace {

constexpr int kPanel = kPanelColumns;
constexpr int kRowTile = 8;  // rows of C per kernel call: 2 × 8 accumulators of the 32
using simd::kHalf;
using simd::laneMask;

// Rounds 16 + 16 floats to bf16 and interleaves them into 16 words: word j = even[j] in its
// low half, odd[j] in its high half. Lanes outside `mask` are zero.
CALLIGRAPHY_BF16_TARGET inline __m512i interleavedWords(const float* even, const float* odd,
                                                        __mmask16 mask) {
    const __m512 low = _mm512_maskz_loadu_ps(mask, even);
    const __m512 high = odd != nullptr ? _mm512_maskz_loadu_ps(mask, odd) : _mm512_setzero_ps();
    return simd::interleavedWords(low, high);
}

// Rounds `count` consecutive floats to bf16 in order: (count + 1) / 2 words, the last one's high
// half zero when count is odd.
CALLIGRAPHY_BF16_TARGET void convertRow(const float* source, int count, std::uint32_t* words) {
    for (int at = 0; at < count; at += 2 * kHalf) {
        const int left = count - at;
        const __m512 low = _mm512_maskz_loadu_ps(laneMask(left), source + at);
        const __m512 high = _mm512_maskz_loadu_ps(laneMask(left - kHalf), source + at + kHalf);
        // cvtne2ps puts its second operand first: bf16 elements in source order.
        const __m512i both = reinterpret_cast<__m512i>(_mm512_cvtne2ps_pbh(high, low));
        _mm512_mask_storeu_epi32(words + at / 2, laneMask((left + 1) / 2), both);
    }
}

CALLIGRAPHY_BF16_TARGET void packPanelsRowMajor(const float* b, int ldb, int k, int n,
                                                std::uint32_t* packed) {
    const int pairs = (k + 1) / 2;
    const int panels = (n + kPanel - 1) / kPanel;
    for (int q = 0; q < panels; ++q) {
        std::uint32_t* panel = packed + static_cast<std::size_t>(q) * pairs * kPanel;
        for (int p = 0; p < pairs; ++p) {
            const float* even = b + static_cast<std::ptrdiff_t>(2 * p) * ldb + q * kPanel;
            const float* odd = 2 * p + 1 < k ? even + ldb : nullptr;
            for (int h = 0; h < 2; ++h) {
                const int columns = n - q * kPanel - h * kHalf;
                const __m512i words = interleavedWords(
                    even + h * kHalf, odd ? odd + h * kHalf : nullptr, laneMask(columns));
                _mm512_storeu_si512(panel + static_cast<std::size_t>(p) * kPanel + h * kHalf,
                                    words);
            }
        }
    }
}

// Where the 16 lanes of one half-panel of a row go: one masked store per run they touch, each
// at `offset` from the row's start (the address lane 0 would have; masked-off lanes are not
// touched). Without runs a half is one piece; with a convolution's runs (one per image, 16,
// 49 or 196 positions here) at most three.
struct HalfPanel {
    __mmask16 lanes = 0;  // the half's columns that exist
    int pieces = 0;       // mask and offset hold `pieces` entries, no more
    __mmask16 mask[kHalf];
    std::ptrdiff_t offset[kHalf];
};

HalfPanel halfPanel(const ProductStore& store, int column, int count) {
    HalfPanel half;
    if (count <= 0) {
        return half;
    }
    half.lanes = laneMask(count);
    if (store.run == 0) {
        half.mask[0] = laneMask(count);
        half.offset[0] = column;
        half.pieces = 1;
        return half;
    }
    for (int lane = 0; lane < count;) {
        const int j = column + lane, image = j / store.run, position = j % store.run;
        const int length = std::min(count - lane, store.run - position);
        half.mask[half.pieces] = static_cast<__mmask16>(laneMask(length) << lane);
        half.offset[half.pieces] = image * store.runStride + position - lane;
        ++half.pieces;
        lane += length;
    }
    return half;
}

// One tile of C: `Rows` rows (≤ kRowTile) from `row` × one panel (≤ 32 columns, the halves'
// lanes), stored through `store`.
template <int Rows>
CALLIGRAPHY_BF16_TARGET void multiplyTile(int pairs, const std::uint32_t* a, int lda,
                                          const std::uint32_t* panel, const ProductStore& store,
                                          int row, int column, const HalfPanel (&halves)[2]) {
    __m512 acc[Rows][2];
#pragma GCC unroll 8
    for (int r = 0; r < Rows; ++r) {
        acc[r][0] = _mm512_setzero_ps();
        acc[r][1] = _mm512_setzero_ps();
    }
    for (int p = 0; p < pairs; ++p) {
        const __m512bh b0 = reinterpret_cast<__m512bh>(_mm512_loadu_si512(panel));
        const __m512bh b1 = reinterpret_cast<__m512bh>(_mm512_loadu_si512(panel + kHalf));
        panel += kPanel;
#pragma GCC unroll 8
        for (int r = 0; r < Rows; ++r) {
            const __m512bh word = reinterpret_cast<__m512bh>(
                _mm512_set1_epi32(static_cast<int>(a[static_cast<std::ptrdiff_t>(r) * lda + p])));
            acc[r][0] = _mm512_dpbf16_ps(acc[r][0], word, b0);
            acc[r][1] = _mm512_dpbf16_ps(acc[r][1], word, b1);
        }
    }
    __m512 columnBias[2] = {_mm512_setzero_ps(), _mm512_setzero_ps()};
    if (store.columnBias != nullptr) {
        for (int h = 0; h < 2; ++h) {
            columnBias[h] =
                _mm512_maskz_loadu_ps(halves[h].lanes, store.columnBias + column + h * kHalf);
        }
    }
    // Unrolled, so that the accumulators stay in registers.
#pragma GCC unroll 8
    for (int r = 0; r < Rows; ++r) {
        float* start = store.c + static_cast<std::ptrdiff_t>(row + r) * store.ldc;
#pragma GCC unroll 2
        for (int h = 0; h < 2; ++h) {
            const HalfPanel& half = halves[h];
            __m512 value = acc[r][h];
            if (store.accumulate) {  // no runs (multiply() checks): the half's own lanes
                value = _mm512_add_ps(
                    value, _mm512_maskz_loadu_ps(half.lanes, start + column + h * kHalf));
            }
            if (store.rowBias != nullptr) {
                value = _mm512_add_ps(value, _mm512_set1_ps(store.rowBias[row + r]));
            }
            if (store.columnBias != nullptr) {
                value = _mm512_add_ps(value, columnBias[h]);
            }
            if (store.relu) {  // zero-masked: GCC 12's plain max trips -Wmaybe-uninitialized
                value = _mm512_maskz_max_ps(0xFFFF, value, _mm512_setzero_ps());
            }
            for (int piece = 0; piece < half.pieces; ++piece) {
                _mm512_mask_storeu_ps(start + half.offset[piece], half.mask[piece], value);
            }
        }
    }
}

using TileKernel = void (*)(int, const std::uint32_t*, int, const std::uint32_t*,
                            const ProductStore&, int, int, const HalfPanel (&)[2]);

TileKernel tileKernel(int rows) {
    static const TileKernel kernels[kRowTile] = {multiplyTile<1>, multiplyTile<2>, multiplyTile<3>,
                                                 multiplyTile<4>, multiplyTile<5>, multiplyTile<6>,
                                                 multiplyTile<7>, multiplyTile<8>};
    return kernels[rows - 1];
}

}  // namespace

bool cpuSupported() {
    static const bool supported =
        __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
        __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512bf16");
    return supported;
}

int packRows(const float* a, int lda, bool transposed, int m, int k, WordBuffer& packed) {
    const int pairs = (k + 1) / 2;
    packed.resize(static_cast<std::size_t>(m) * pairs);
    std::vector<float> column(transposed ? static_cast<std::size_t>(k) : 0);
    for (int r = 0; r < m; ++r) {
        const float* row = a + static_cast<std::ptrdiff_t>(r) * lda;
        if (transposed) {  // row r of aᵀ is column r of a
            for (int i = 0; i < k; ++i) {
                column[static_cast<std::size_t>(i)] = a[static_cast<std::ptrdiff_t>(i) * lda + r];
            }
            row = column.data();
        }
        convertRow(row, k, packed.data() + static_cast<std::size_t>(r) * pairs);
    }
    return pairs;
}

void packPanels(const float* b, int ldb, bool transposed, int k, int n, WordBuffer& packed) {
    const int pairs = (k + 1) / 2;
    const int panels = (n + kPanel - 1) / kPanel;
    packed.resize(static_cast<std::size_t>(panels) * pairs * kPanel);
    if (!transposed) {
        packPanelsRowMajor(b, ldb, k, n, packed.data());
        return;
    }
    std::vector<float> rowMajor(static_cast<std::size_t>(k) * n);  // B = bᵀ, K × N
    for (int j = 0; j < n; ++j) {
        for (int i = 0; i < k; ++i) {
            rowMajor[static_cast<std::size_t>(i) * n + j] =
                b[static_cast<std::ptrdiff_t>(j) * ldb + i];
        }
    }
    packPanelsRowMajor(rowMajor.data(), n, k, n, packed.data());
}

void multiply(int m, int n, int pairs, const std::uint32_t* a, const std::uint32_t* b,
              const ProductStore& store) {
    if (store.accumulate && store.run != 0) {
        throw std::logic_error("bf16::multiply: accumulating into runs of columns");
    }
    const int panels = (n + kPanel - 1) / kPanel;
    // About four blocks of panels keep two cores busy; the cut depends on the shape alone.
    const int panelsPerBlock = std::max(1, (panels + 3) / 4);
    const int blocks = (panels + panelsPerBlock - 1) / panelsPerBlock;
    const std::size_t workPerBlock =
        static_cast<std::size_t>(panelsPerBlock) * kPanel * static_cast<std::size_t>(m) * pairs;
    parallelFor(
        static_cast<std::size_t>(blocks),
        [&](std::size_t block) {
            const int firstPanel = static_cast<int>(block) * panelsPerBlock;
            const int endPanel = std::min(panels, firstPanel + panelsPerBlock);
            for (int q = firstPanel; q < endPanel; ++q) {
                const std::uint32_t* panel = b + static_cast<std::size_t>(q) * pairs * kPanel;
                const int column = q * kPanel, columns = std::min(kPanel, n - column);
                const HalfPanel halves[2] = {halfPanel(store, column, columns),
                                             halfPanel(store, column + kHalf, columns - kHalf)};
                for (int i = 0; i < m; i += kRowTile) {
                    tileKernel(std::min(kRowTile, m - i))(pairs,
                                                          a + static_cast<std::size_t>(i) * pairs,
                                                          pairs, panel, store, i, column, halves);
                }
            }
        },
        workPerBlock);
}

void multiply(int m, int n, int pairs, const std::uint32_t* a, const std::uint32_t* b, float beta,
              float* c, int ldc) {
    ProductStore store;
    store.c = c;
    store.ldc = ldc;
    store.accumulate = beta != 0.0f;
    multiply(m, n, pairs, a, b, store);
}

}  // namespace calligraphy::nn::bf16
