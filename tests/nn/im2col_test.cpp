// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "core/random.h"
#include "nn/im2col.h"

using namespace calligraphy;
using namespace calligraphy::nn;

namespace {

ConvGeometry geometry(int channels, int height, int width, int kernel, int stride, int pad) {
    return {channels,
            height,
            width,
            kernel,
            stride,
            pad,
            (height + 2 * pad - kernel) / stride + 1,
            (width + 2 * pad - kernel) / stride + 1};
}

// The definitions in im2col.h, element by element.
std::vector<float> unfoldedByDefinition(const std::vector<float>& input, int batch,
                                        const ConvGeometry& g) {
    const int spatial = g.outHeight * g.outWidth, columns = batch * spatial;
    std::vector<float> cols(static_cast<std::size_t>(g.channels) * g.kernel * g.kernel * columns);
    for (int c = 0; c < g.channels; ++c) {
        for (int ky = 0; ky < g.kernel; ++ky) {
            for (int kx = 0; kx < g.kernel; ++kx) {
                for (int n = 0; n < batch; ++n) {
                    for (int oy = 0; oy < g.outHeight; ++oy) {
                        for (int ox = 0; ox < g.outWidth; ++ox) {
                            const int y = oy * g.stride - g.pad + ky,
                                      x = ox * g.stride - g.pad + kx;
                            const bool inside = y >= 0 && y < g.height && x >= 0 && x < g.width;
                            const std::size_t row = (c * g.kernel + ky) * g.kernel + kx;
                            cols[row * columns + (n * g.outHeight + oy) * g.outWidth + ox] =
                                inside ? input[((static_cast<std::size_t>(n) * g.channels + c) *
                                                    g.height +
                                                y) *
                                                   g.width +
                                               x]
                                       : 0.0f;
                        }
                    }
                }
            }
        }
    }
    return cols;
}

// The adjoint as a scatter in ascending kernel offset: the order of the sums col2im promises.
void foldedByScatter(const std::vector<float>& cols, int batch, const ConvGeometry& g,
                     std::vector<float>& output) {
    const int spatial = g.outHeight * g.outWidth, columns = batch * spatial;
    for (int n = 0; n < batch; ++n) {
        for (int c = 0; c < g.channels; ++c) {
            for (int ky = 0; ky < g.kernel; ++ky) {
                for (int kx = 0; kx < g.kernel; ++kx) {
                    for (int oy = 0; oy < g.outHeight; ++oy) {
                        for (int ox = 0; ox < g.outWidth; ++ox) {
                            const int y = oy * g.stride - g.pad + ky,
                                      x = ox * g.stride - g.pad + kx;
                            if (y < 0 || y >= g.height || x < 0 || x >= g.width) {
                                continue;
                            }
                            const std::size_t row = (c * g.kernel + ky) * g.kernel + kx;
                            output[((static_cast<std::size_t>(n) * g.channels + c) * g.height + y) *
                                       g.width +
                                   x] +=
                                cols[row * columns + (n * g.outHeight + oy) * g.outWidth + ox];
                        }
                    }
                }
            }
        }
    }
}

std::vector<float> randomValues(Random& random, std::size_t count) {
    std::vector<float> values(count);
    for (float& value : values) {
        value = static_cast<float>(random.normal());
    }
    return values;
}

bool sameBits(const std::vector<float>& a, const std::vector<float>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), sizeof(float) * a.size()) == 0;
}

class Unfolding : public ::testing::TestWithParam<ConvGeometry> {};

}  // namespace

TEST_P(Unfolding, Im2colIsItsDefinition) {
    const ConvGeometry g = GetParam();
    Random random(7);
    for (const int batch : {1, 3}) {
        const std::vector<float> input =
            randomValues(random, static_cast<std::size_t>(batch) * g.channels * g.height * g.width);
        std::vector<float> cols(unfoldedByDefinition(input, batch, g).size(), -7.0f);
        im2col(input.data(), batch, g, cols.data());
        EXPECT_TRUE(sameBits(cols, unfoldedByDefinition(input, batch, g))) << "batch " << batch;
    }
}

TEST_P(Unfolding, Col2imAddsInTheScattersOrderToTheBit) {
    const ConvGeometry g = GetParam();
    Random random(11);
    for (const int batch : {1, 3}) {
        const std::size_t mapFloats =
            static_cast<std::size_t>(batch) * g.channels * g.height * g.width;
        const std::vector<float> cols =
            randomValues(random, static_cast<std::size_t>(g.channels) * g.kernel * g.kernel *
                                     batch * g.outHeight * g.outWidth);
        const std::vector<float> start = randomValues(random, mapFloats);  // as a bias would be
        std::vector<float> folded = start, expected = start;
        col2im(cols.data(), batch, g, folded.data());
        foldedByScatter(cols, batch, g, expected);
        EXPECT_TRUE(sameBits(folded, expected)) << "batch " << batch;
        EXPECT_FALSE(sameBits(folded, start));
    }
}

// The auto-encoder's six geometries (Table 1), then strides, pads and shapes it does not use;
// the last two too wide for the AVX-512 path (rows over 32 floats, over 16 outputs), so on a
// CPU with AVX-512 both paths are checked.
INSTANTIATE_TEST_SUITE_P(Geometries, Unfolding,
                         ::testing::Values(geometry(1, 28, 28, 4, 2, 1),
                                           geometry(32, 14, 14, 4, 2, 1),
                                           geometry(64, 7, 7, 4, 2, 2), geometry(64, 7, 7, 3, 2, 1),
                                           geometry(128, 4, 4, 3, 2, 1), geometry(2, 9, 5, 3, 1, 1),
                                           geometry(3, 11, 8, 3, 3, 0),
                                           geometry(2, 10, 13, 5, 2, 3), geometry(1, 6, 6, 1, 1, 0),
                                           geometry(2, 8, 8, 2, 2, 0), geometry(2, 40, 6, 3, 1, 1),
                                           geometry(1, 9, 70, 4, 2, 1)));
