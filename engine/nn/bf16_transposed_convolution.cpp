// SPDX-License-Identifier: Apache-2.0
#include "nn/bf16_transposed_convolution.h"

#include <cstddef>
#include <vector>

#include "nn/bf16_implicit_product.h"

namespace calligraphy::nn::bf16 {

namespace {

int ceilDivide(int a, int b) {
    return (a + b - 1) / b;
}

// One output phase: the taps ky = ry + t·s (t < tapsY), likewise in x.
struct Phase {
    int ry, rx, tapsY, tapsX;
};

std::vector<Phase> phases(const TransposedGeometry& g) {
    std::vector<Phase> all;
    for (int ry = 0; ry < g.stride; ++ry) {
        for (int rx = 0; rx < g.stride; ++rx) {
            all.push_back(
                {ry, rx, ceilDivide(g.kernel - ry, g.stride), ceilDivide(g.kernel - rx, g.stride)});
        }
    }
    return all;
}

// The input padded so that every tap of every output lands inside: input row iy at padded
// row iy + (T − 1), T the most taps a phase has; an output's start is its padded row
// ⌊(oy + p)/s⌋ (tap T − 1), and tap t is T − 1 − t rows further.
implicit::PaddedLayout paddedLayout(const TransposedGeometry& g) {
    const int taps = ceilDivide(g.kernel, g.stride);
    implicit::PaddedLayout layout;
    layout.channels = g.inChannels;
    layout.height = (g.outHeight - 1 + g.pad) / g.stride + taps;
    layout.width = (g.outWidth - 1 + g.pad) / g.stride + taps;
    layout.border = taps - 1;
    return layout;
}

std::size_t phaseWords(const TransposedGeometry& g, const Phase& phase) {
    const std::size_t pairs =
        static_cast<std::size_t>(phase.tapsY) * phase.tapsX * g.inChannels / 2;
    return static_cast<std::size_t>(ceilDivide(g.outChannels, kPanelColumns)) * pairs *
           kPanelColumns;
}

}  // namespace

bool transposesImplicitly(const TransposedGeometry& g) {
    return cpuSupported() && g.inChannels % 2 == 0 && g.kernel >= g.stride && g.outChannels >= 16;
}

void packTransposedFilters(const float* weight, const TransposedGeometry& g, WordBuffer& packed) {
    std::size_t total = 0;
    for (const Phase& phase : phases(g)) {
        total += phaseWords(g, phase);
    }
    packed.resize(total);
    std::size_t offset = 0;
    WordBuffer words;
    for (const Phase& phase : phases(g)) {
        // W' (outChannels × inner), inner in the order (ty, tx, ci); B = W'ᵀ.
        const int inner = phase.tapsY * phase.tapsX * g.inChannels;
        std::vector<float> reordered(static_cast<std::size_t>(g.outChannels) * inner);
        for (int co = 0; co < g.outChannels; ++co) {
            for (int ty = 0; ty < phase.tapsY; ++ty) {
                for (int tx = 0; tx < phase.tapsX; ++tx) {
                    const int ky = phase.ry + ty * g.stride, kx = phase.rx + tx * g.stride;
                    for (int ci = 0; ci < g.inChannels; ++ci) {
                        reordered[static_cast<std::size_t>(co) * inner +
                                  static_cast<std::size_t>(ty * phase.tapsX + tx) * g.inChannels +
                                  ci] =
                            weight[((static_cast<std::size_t>(ci) * g.outChannels + co) * g.kernel +
                                    ky) *
                                       g.kernel +
                                   kx];
                    }
                }
            }
        }
        packPanels(reordered.data(), inner, true, inner, g.outChannels, words);
        std::copy(words.begin(), words.end(), packed.begin() + static_cast<std::ptrdiff_t>(offset));
        offset += phaseWords(g, phase);
    }
}

void convolveTransposed(const float* input, int batch, const TransposedGeometry& g,
                        const std::uint32_t* packedFilters, const float* bias, bool relu,
                        float* output) {
    const implicit::PaddedLayout layout = paddedLayout(g);
    const std::uint32_t* images = implicit::padImages(input, batch, g.inHeight, g.inWidth, layout);
    const int taps = ceilDivide(g.kernel, g.stride);
    const std::size_t outputItem =
        static_cast<std::size_t>(g.outChannels) * g.outHeight * g.outWidth;
    const std::uint32_t* filters = packedFilters;
    for (const Phase& phase : phases(g)) {
        // The phase's output rows and columns: oy ≡ ry − p (mod s), from the first in range.
        const int firstY = ((phase.ry - g.pad) % g.stride + g.stride) % g.stride;
        const int firstX = ((phase.rx - g.pad) % g.stride + g.stride) % g.stride;
        const int rows = firstY < g.outHeight ? ceilDivide(g.outHeight - firstY, g.stride) : 0;
        const int columns = firstX < g.outWidth ? ceilDivide(g.outWidth - firstX, g.stride) : 0;
        implicit::Product product;
        for (int ty = 0; ty < phase.tapsY; ++ty) {
            for (int tx = 0; tx < phase.tapsX; ++tx) {
                product.segmentStart.push_back(
                    static_cast<int>(layout.at(taps - 1 - ty, 0, taps - 1 - tx)));
            }
        }
        product.segmentPairs = layout.pairs();
        product.pairStride = layout.width;
        product.filters = filters;
        product.outputs = g.outChannels;
        product.outputStride = g.outHeight * g.outWidth;
        product.bias = bias;
        product.relu = relu;
        const int perImage = rows * columns;
        if (perImage > 0) {
            implicit::run(
                product, batch * perImage, [&](int i, const std::uint32_t*& start, float*& out) {
                    const int n = i / perImage, position = i % perImage;
                    const int oy = firstY + (position / columns) * g.stride;
                    const int ox = firstX + (position % columns) * g.stride;
                    start = images + static_cast<std::size_t>(n) * layout.words() +
                            layout.at((oy + g.pad) / g.stride, 0, (ox + g.pad) / g.stride);
                    out = output + static_cast<std::size_t>(n) * outputItem +
                          static_cast<std::size_t>(oy) * g.outWidth + ox;
                });
        }
        filters += phaseWords(g, phase);
    }
}

}  // namespace calligraphy::nn::bf16
