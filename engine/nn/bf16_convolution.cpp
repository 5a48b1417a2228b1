// SPDX-License-Identifier: Apache-2.0
#include "nn/bf16_convolution.h"

#include <algorithm>
#include <array>
#include <cstddef>
#include <vector>

#include "nn/bf16_implicit_product.h"

namespace calligraphy::nn::bf16 {

namespace {

implicit::PaddedLayout paddedLayout(const ConvGeometry& g) {
    implicit::PaddedLayout layout;
    layout.channels = g.channels;
    layout.height = (g.outHeight - 1) * g.stride + g.kernel;  // the rows the kernel reaches
    layout.width = (g.outWidth - 1) * g.stride + g.kernel;
    layout.border = g.pad;
    return layout;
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

void convolve(const float* input, int batch, const ConvGeometry& g, int filters,
              const std::uint32_t* packedFilters, const float* bias, bool relu, float* output) {
    const implicit::PaddedLayout layout = paddedLayout(g);
    const std::uint32_t* images = implicit::padImages(input, batch, g.height, g.width, layout);
    const int spatial = g.outHeight * g.outWidth;
    implicit::Product product;
    for (int ky = 0; ky < g.kernel; ++ky) {
        for (int kx = 0; kx < g.kernel; ++kx) {
            product.segmentStart.push_back(static_cast<int>(layout.at(ky, 0, kx)));
        }
    }
    product.segmentPairs = layout.pairs();
    product.pairStride = layout.width;
    product.filters = packedFilters;
    product.outputs = filters;
    product.outputStride = spatial;
    product.bias = bias;
    product.relu = relu;
    implicit::run(product, batch * spatial, [&](int i, const std::uint32_t*& start, float*& out) {
        const int n = i / spatial, position = i % spatial;
        const int oy = position / g.outWidth, ox = position % g.outWidth;
        start = images + static_cast<std::size_t>(n) * layout.words() +
                layout.at(oy * g.stride, 0, ox * g.stride);
        out = output + static_cast<std::size_t>(n) * filters * spatial + position;
    });
}

}  // namespace calligraphy::nn::bf16
