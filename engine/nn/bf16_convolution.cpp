#include "nn/bf16_convolution.h"

#include <algorithm>
#include <array>
#include <cstddef>
#include <vector>

#include "core/parallel.h"
#include "nn/bf16_simd.h"

namespace calligraphy::nn::bf16 {

namespace {

using simd::kHalf;
using simd::laneMask;

constexpr int kRowTile = 8;  // output positions per kernel call: 2 × 8 accumulators of the 32

// The padded copy of one image, a word per pair of channels: row Y holds C/2 lines of `width`
// words, line c/2 the pairs (c, c + 1) of map row Y − pad (zero in the padding).
struct PaddedImage {
    int height, width;     // the rows and columns the kernel reaches
    int pairsPerPosition;  // C / 2
    std::size_t words;

    explicit PaddedImage(const ConvGeometry& g)
        : height((g.outHeight - 1) * g.stride + g.kernel),
          width((g.outWidth - 1) * g.stride + g.kernel),
          pairsPerPosition(g.channels / 2),
          words(static_cast<std::size_t>(height) * width * pairsPerPosition) {}

    // The word of channel pair `pair` at padded (y, x).
    std::size_t at(int y, int pair, int x) const {
        return (static_cast<std::size_t>(y) * pairsPerPosition + static_cast<std::size_t>(pair)) *
                   static_cast<std::size_t>(width) +
               static_cast<std::size_t>(x);
    }
};

CALLIGRAPHY_BF16_TARGET void padImage(const float* image, const ConvGeometry& g,
                                      const PaddedImage& padded, std::uint32_t* words) {
    std::fill_n(words, padded.words, 0u);
    const std::size_t mapSize = static_cast<std::size_t>(g.height) * g.width;
    const int heldRows = std::max(0, std::min(g.height, padded.height - g.pad));
    const int heldColumns = std::max(0, std::min(g.width, padded.width - g.pad));
    for (int y = 0; y < heldRows; ++y) {
        for (int pair = 0; pair < padded.pairsPerPosition; ++pair) {
            const float* even = image + 2 * static_cast<std::size_t>(pair) * mapSize +
                                static_cast<std::size_t>(y) * g.width;
            std::uint32_t* line = words + padded.at(y + g.pad, pair, g.pad);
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

// Where one tile's rows read and write.
struct TileRows {
    const std::uint32_t* start[kRowTile];  // the padded copy at (oy·s, ox·s), first pair
    float* output[kRowTile];               // the output at (n, filter 0, oy, ox)
};

// `Rows` output positions × one panel of 32 filters (`lanes` of each half real).
template <int Rows>
CALLIGRAPHY_BF16_TARGET void convolutionTile(const TileRows& rows, const int* segmentStart,
                                             int segments, int segmentPairs, int pairStride,
                                             const std::uint32_t* panel, const float* bias,
                                             bool relu, int spatial, int filter,
                                             const __mmask16 (&lanes)[2]) {
    __m512 acc[Rows][2];
#pragma GCC unroll 8
    for (int r = 0; r < Rows; ++r) {
        acc[r][0] = _mm512_setzero_ps();
        acc[r][1] = _mm512_setzero_ps();
    }
    for (int s = 0; s < segments; ++s) {
        const std::uint32_t* a[Rows];
#pragma GCC unroll 8
        for (int r = 0; r < Rows; ++r) {
            a[r] = rows.start[r] + segmentStart[s];
        }
        for (int p = 0; p < segmentPairs; ++p) {
            const __m512bh b0 = reinterpret_cast<__m512bh>(_mm512_loadu_si512(panel));
            const __m512bh b1 = reinterpret_cast<__m512bh>(_mm512_loadu_si512(panel + kHalf));
            panel += kPanelColumns;
            const int at = p * pairStride;
#pragma GCC unroll 8
            for (int r = 0; r < Rows; ++r) {
                const __m512bh word =
                    reinterpret_cast<__m512bh>(_mm512_set1_epi32(static_cast<int>(a[r][at])));
                acc[r][0] = _mm512_dpbf16_ps(acc[r][0], word, b0);
                acc[r][1] = _mm512_dpbf16_ps(acc[r][1], word, b1);
            }
        }
    }
    // Lane j of half h is filter `filter + 16h + j`, spatial floats apart in the output.
    alignas(64) std::array<int, kHalf> stride{};
    for (int j = 0; j < kHalf; ++j) {
        stride[static_cast<std::size_t>(j)] = j * spatial;
    }
    const __m512i index = _mm512_load_si512(stride.data());
    __m512 biases[2];
    for (int h = 0; h < 2; ++h) {
        biases[h] = _mm512_maskz_loadu_ps(lanes[h], bias + filter + h * kHalf);
    }
#pragma GCC unroll 8
    for (int r = 0; r < Rows; ++r) {
#pragma GCC unroll 2
        for (int h = 0; h < 2; ++h) {
            __m512 value = _mm512_add_ps(acc[r][h], biases[h]);
            if (relu) {  // zero-masked: GCC 12's plain max trips -Wmaybe-uninitialized
                value = _mm512_maskz_max_ps(0xFFFF, value, _mm512_setzero_ps());
            }
            float* base =
                rows.output[r] + static_cast<std::ptrdiff_t>(filter + h * kHalf) * spatial;
            _mm512_mask_i32scatter_ps(base, lanes[h], index, value, 4);
        }
    }
}

using TileKernel = void (*)(const TileRows&, const int*, int, int, int, const std::uint32_t*,
                            const float*, bool, int, int, const __mmask16 (&)[2]);

TileKernel tileKernel(int rows) {
    static const TileKernel kernels[kRowTile] = {
        convolutionTile<1>, convolutionTile<2>, convolutionTile<3>, convolutionTile<4>,
        convolutionTile<5>, convolutionTile<6>, convolutionTile<7>, convolutionTile<8>};
    return kernels[rows - 1];
}

}  // namespace

bool convolvesImplicitly(const ConvGeometry& g) {
    return cpuSupported() && g.channels % 2 == 0;
}

int packFilters(const float* weight, int filters, const ConvGeometry& g, WordBuffer& packed) {
    const int offsets = g.kernel * g.kernel, inner = offsets * g.channels;
    // W' (filters × inner), inner in the order (ky, kx, c); B = W'ᵀ.
    std::vector<float> reordered(static_cast<std::size_t>(filters) * inner);
    for (int f = 0; f < filters; ++f) {
        for (int c = 0; c < g.channels; ++c) {
            for (int k = 0; k < offsets; ++k) {
                reordered[static_cast<std::size_t>(f) * inner + k * g.channels + c] =
                    weight[(static_cast<std::size_t>(f) * g.channels + c) * offsets + k];
            }
        }
    }
    packPanels(reordered.data(), inner, true, inner, filters, packed);
    return inner / 2;
}

void convolve(const float* input, int batch, const ConvGeometry& g, int filters, int pairs,
              const std::uint32_t* packedFilters, const float* bias, bool relu, float* output) {
    const PaddedImage padded(g);
    const std::size_t mapSize = static_cast<std::size_t>(g.height) * g.width;
    const int spatial = g.outHeight * g.outWidth;
    // The calling thread's buffer, by pointer: named inside the parallel loops, a thread_local
    // would be each pool thread's own.
    static thread_local WordBuffer buffer;
    buffer.resize(padded.words * static_cast<std::size_t>(batch));
    std::uint32_t* const images = buffer.data();
    parallelFor(
        static_cast<std::size_t>(batch),
        [&](std::size_t n) {
            padImage(input + n * g.channels * mapSize, g, padded, images + n * padded.words);
        },
        mapSize * g.channels);
    std::vector<int> segmentStart(static_cast<std::size_t>(g.kernel) * g.kernel);
    for (int ky = 0; ky < g.kernel; ++ky) {
        for (int kx = 0; kx < g.kernel; ++kx) {
            segmentStart[static_cast<std::size_t>(ky * g.kernel + kx)] =
                static_cast<int>(padded.at(ky, 0, kx));
        }
    }
    const int positions = batch * spatial;
    const int tiles = (positions + kRowTile - 1) / kRowTile;
    const int panels = (filters + kPanelColumns - 1) / kPanelColumns;
    // About four blocks of tiles keep two cores busy; the cut depends on the shape alone.
    const int tilesPerBlock = std::max(1, (tiles + 3) / 4);
    const int blocks = (tiles + tilesPerBlock - 1) / tilesPerBlock;
    parallelFor(
        static_cast<std::size_t>(blocks),
        [&](std::size_t block) {
            const int firstTile = static_cast<int>(block) * tilesPerBlock;
            const int endTile = std::min(tiles, firstTile + tilesPerBlock);
            for (int tile = firstTile; tile < endTile; ++tile) {
                const int first = tile * kRowTile, count = std::min(kRowTile, positions - first);
                TileRows rows{};
                for (int r = 0; r < count; ++r) {
                    const int n = (first + r) / spatial, position = (first + r) % spatial;
                    const int oy = position / g.outWidth, ox = position % g.outWidth;
                    rows.start[r] = images + static_cast<std::size_t>(n) * padded.words +
                                    padded.at(oy * g.stride, 0, ox * g.stride);
                    rows.output[r] =
                        output + static_cast<std::size_t>(n) * filters * spatial + position;
                }
                for (int q = 0; q < panels; ++q) {
                    const int filter = q * kPanelColumns;
                    const __mmask16 lanes[2] = {laneMask(filters - filter),
                                                laneMask(filters - filter - kHalf)};
                    tileKernel(count)(
                        rows, segmentStart.data(), g.kernel * g.kernel, padded.pairsPerPosition,
                        padded.width,
                        packedFilters + static_cast<std::size_t>(q) * pairs * kPanelColumns, bias,
                        relu, spatial, filter, lanes);
                }
            }
        },
        static_cast<std::size_t>(tilesPerBlock) * kRowTile * pairs * filters);
}

}  // namespace calligraphy::nn::bf16
