// SPDX-License-Identifier: Apache-2.0
// Inference with the work of several passes done in one (nn/activation.h, bf16::ProductStore,
// the implicit convolutions of nn/bf16_convolution.h and nn/bf16_transposed_convolution.h):
// each fused path against the separate passes it replaces — to the bit where the sums are the
// same, to fp32 rounding where their order changes — and our sigmoid against libm's.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <vector>

#include "core/random.h"
#include "nn/activation.h"
#include "nn/activations.h"
#include "nn/bf16_convolution.h"
#include "nn/bf16_gemm.h"
#include "nn/bf16_transposed_convolution.h"
#include "nn/conv2d.h"
#include "nn/conv_transpose2d.h"
#include "nn/dense.h"
#include "nn/im2col.h"
#include "nn/sequential.h"
#include "support/thread_count.h"

using namespace calligraphy;
using namespace calligraphy::nn;

namespace {

std::vector<float> uniformValues(std::size_t count, Random& random, double low = -1,
                                 double high = 1) {
    std::vector<float> values(count);
    for (float& value : values) {
        value = static_cast<float>(random.uniform(low, high));
    }
    return values;
}

bool sameBits(const float* a, const float* b, std::size_t count) {
    return std::memcmp(a, b, count * sizeof(float)) == 0;
}

TEST(Sigmoid, WithinFourUlpOfLibmAndTheSameOnBothPaths) {
    std::vector<float> x;
    for (float v = -40.0f; v <= 40.0f; v += 0.0137f) {
        x.push_back(v);
    }
    for (const float v : {0.0f, -0.0f, 1e-8f, -1e-8f, 87.0f, -87.0f, 100.0f, -100.0f}) {
        x.push_back(v);
    }
    std::vector<float> y(x.size());
    activate(Activation::Sigmoid, x.data(), y.data(), x.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
        const double exact = 1.0 / (1.0 + std::exp(-double{x[i]}));
        const double ulp = std::max(double{std::numeric_limits<float>::min()},
                                    std::ldexp(1.0, std::ilogb(exact) - 23));
        ASSERT_LE(std::abs(y[i] - exact), 4 * ulp + 2e-38) << "sigmoid(" << x[i] << ")";
        ASSERT_EQ(y[i], portableSigmoid(x[i])) << "sigmoid(" << x[i] << "), the two paths";
    }
    EXPECT_EQ(y[x.size() - 2], 1.0f);  // sigmoid(100)
    EXPECT_GE(y[x.size() - 1], 0.0f);  // sigmoid(−100): 0 to within 2·10⁻³⁸
    EXPECT_LT(y[x.size() - 1], 2e-38f);
}

TEST(FusedProductStore, BiasesReluAndRunsGiveTheBitsOfSeparatePasses) {
    SKIP_WITHOUT_BF16();
    Random random(3);
    // A convolution's product: 40 filters × 5 images of 49 positions, from 70 unfolded rows.
    const int m = 40, k = 70, run = 49, images = 5, n = run * images;
    const std::vector<float> a = uniformValues(static_cast<std::size_t>(m) * k, random);
    const std::vector<float> b = uniformValues(static_cast<std::size_t>(k) * n, random);
    const std::vector<float> rowBias = uniformValues(m, random);
    const std::vector<float> columnBias = uniformValues(n, random);
    bf16::WordBuffer packedA, packedB;
    const int pairs = bf16::packRows(a.data(), k, false, m, k, packedA);
    bf16::packPanels(b.data(), n, false, k, n, packedB);
    std::vector<float> plain(static_cast<std::size_t>(m) * n);
    bf16::multiply(m, n, pairs, packedA.data(), packedB.data(), 0.0f, plain.data(), n);

    // Row bias, ReLU, and each image's run of columns to its own NCHW item.
    std::vector<float> expected(plain.size()), fused(plain.size(), -7.0f);
    for (int r = 0; r < m; ++r) {
        for (int j = 0; j < n; ++j) {
            const float v = plain[static_cast<std::size_t>(r) * n + j] + rowBias[r];
            expected[static_cast<std::size_t>(j / run) * m * run +
                     static_cast<std::size_t>(r) * run + j % run] = v > 0.0f ? v : 0.0f;
        }
    }
    bf16::ProductStore store;
    store.c = fused.data();
    store.ldc = run;
    store.rowBias = rowBias.data();
    store.relu = true;
    store.run = run;
    store.runStride = static_cast<std::ptrdiff_t>(m) * run;
    bf16::multiply(m, n, pairs, packedA.data(), packedB.data(), store);
    EXPECT_TRUE(sameBits(expected.data(), fused.data(), expected.size()));

    // Column bias without ReLU, rows in place (a dense layer's Y = X·Wᵀ + b).
    for (int r = 0; r < m; ++r) {
        for (int j = 0; j < n; ++j) {
            const std::size_t at = static_cast<std::size_t>(r) * n + j;
            expected[at] = plain[at] + columnBias[j];
        }
    }
    bf16::ProductStore dense;
    dense.c = fused.data();
    dense.ldc = n;
    dense.columnBias = columnBias.data();
    bf16::multiply(m, n, pairs, packedA.data(), packedB.data(), dense);
    EXPECT_TRUE(sameBits(expected.data(), fused.data(), expected.size()));
}

// Table 1's auto-encoder shape, small weights of both signs so that every ReLU has work.
Sequential autoEncoderLike(Random& random) {
    Sequential network;
    network.add(std::make_unique<Conv2d>(1, 32, 4, 2, 1));
    network.add(std::make_unique<ReLU>());
    network.add(std::make_unique<Conv2d>(32, 64, 4, 2, 1));
    network.add(std::make_unique<ReLU>());
    network.add(std::make_unique<Conv2d>(64, 128, 4, 2, 2));
    network.add(std::make_unique<ReLU>());
    network.add(std::make_unique<Dense>(2048, 256));
    network.add(std::make_unique<ReLU>());
    network.add(std::make_unique<Dense>(256, 2048));
    network.add(std::make_unique<ReLU>());
    network.add(std::make_unique<Reshape>(128, 4, 4));
    network.add(std::make_unique<ConvTranspose2d>(128, 64, 3, 2, 1));
    network.add(std::make_unique<ReLU>());
    network.add(std::make_unique<ConvTranspose2d>(64, 32, 4, 2, 1));
    network.add(std::make_unique<ReLU>());
    network.add(std::make_unique<ConvTranspose2d>(32, 1, 4, 2, 1));
    network.add(std::make_unique<Sigmoid>());
    for (const Parameter& parameter : network.parameters()) {
        for (float& v : *parameter.value) {
            v = static_cast<float>(random.uniform(-0.15, 0.15));
        }
    }
    return network;
}

TEST(FusedInference, ANetworkGivesTheBitsOfItsLayersOneByOne) {
    Random random(8);
    Sequential network = autoEncoderLike(random);
    Tensor input({6, 1, 28, 28});
    for (std::size_t i = 0; i < input.size(); ++i) {
        input[i] = static_cast<float>(random.uniform());
    }
    for (const Precision precision : {Precision::Fp32, Precision::Bf16}) {
        if (precision == Precision::Bf16 && !bf16::cpuSupported()) {
            continue;
        }
        Tensor layered = input, next;
        for (std::size_t i = 0; i < network.size(); ++i) {
            network.layer(i).infer(layered, next, precision);
            std::swap(layered, next);
        }
        const Tensor& fused = network.infer(input, precision);
        ASSERT_EQ(fused.shape(), layered.shape());
        EXPECT_TRUE(sameBits(fused.data(), layered.data(), fused.size()))
            << precisionName(precision);
        double mean = 0;
        for (std::size_t i = 0; i < fused.size(); ++i) {
            mean += fused[i];
        }
        mean /= static_cast<double>(fused.size());
        EXPECT_GT(mean, 0.05);  // not a degenerate all-zero or all-one reconstruction
        EXPECT_LT(mean, 0.95);
    }
}

}  // namespace

namespace {

struct ConvolutionCase {
    int channels, side, kernel, stride, pad, filters, batch;
};

class ImplicitConvolution : public ::testing::TestWithParam<ConvolutionCase> {};

// The implicit product sums the same bf16 products as im2col + multiply, in another order
// (kernel offset before channel): the two agree to fp32 rounding, and the implicit one gives
// the same bits on one thread as on two.
TEST_P(ImplicitConvolution, AgreesWithTheUnfoldedProductOnEveryTilingEdge) {
    SKIP_WITHOUT_BF16();
    const ConvolutionCase c = GetParam();
    const int out = (c.side + 2 * c.pad - c.kernel) / c.stride + 1;
    const ConvGeometry g{c.channels, c.side, c.side, c.kernel, c.stride, c.pad, out, out};
    ASSERT_TRUE(bf16::convolvesImplicitly(g));
    Random random(static_cast<std::uint64_t>(c.channels * 131 + c.filters * 7 + c.batch));
    const int rows = c.channels * c.kernel * c.kernel, spatial = out * out;
    const std::vector<float> input = uniformValues(
        static_cast<std::size_t>(c.batch) * c.channels * c.side * c.side, random, 0, 1);
    const std::vector<float> weight =
        uniformValues(static_cast<std::size_t>(c.filters) * rows, random, -0.3, 0.3);
    const std::vector<float> bias = uniformValues(c.filters, random);

    // Reference: unfold, product (filters × batch·spatial), bias, ReLU, to NCHW.
    const int columns = c.batch * spatial;
    std::vector<float> cols(static_cast<std::size_t>(rows) * columns);
    im2col(input.data(), c.batch, g, cols.data());
    bf16::WordBuffer packedWeight, packedCols;
    const int pairs = bf16::packRows(weight.data(), rows, false, c.filters, rows, packedWeight);
    bf16::packPanels(cols.data(), columns, false, rows, columns, packedCols);
    std::vector<float> product(static_cast<std::size_t>(c.filters) * columns);
    bf16::multiply(c.filters, columns, pairs, packedWeight.data(), packedCols.data(), 0.0f,
                   product.data(), columns);

    bf16::WordBuffer filters;
    const int filterPairs = bf16::packFilters(weight.data(), c.filters, g, filters);
    EXPECT_EQ(filterPairs, rows / 2);
    const auto convolve = [&] {
        std::vector<float> result(static_cast<std::size_t>(c.batch) * c.filters * spatial, -9.0f);
        bf16::convolve(input.data(), c.batch, g, c.filters, filters.data(), bias.data(), true,
                       result.data());
        return result;
    };
    const auto [one, two] = calligraphy::testing::onOneThreadThenTwo(convolve);
    EXPECT_TRUE(sameBits(one.data(), two.data(), one.size()));
    double largest = 0;
    int positive = 0;
    for (int n = 0; n < c.batch; ++n) {
        for (int f = 0; f < c.filters; ++f) {
            for (int s = 0; s < spatial; ++s) {
                const float v = product[static_cast<std::size_t>(f) * columns + n * spatial + s] +
                                bias[static_cast<std::size_t>(f)];
                const float expected = v > 0.0f ? v : 0.0f;
                const float got = one[(static_cast<std::size_t>(n) * c.filters + f) * spatial + s];
                largest = std::max(largest, double{std::abs(got - expected)});
                positive += got > 0.0f;
            }
        }
    }
    EXPECT_LT(largest, 1e-4) << "a wrong index is off by order 0.1";
    EXPECT_GT(positive, 0);
}

// Row tiles of 8 positions, panels of 32 filters, 16 channel pairs a gather: short of, at and
// past each; strides 1 and 2, pads 0 to 2, odd and even kernels; the auto-encoder's two.
INSTANTIATE_TEST_SUITE_P(Geometries, ImplicitConvolution,
                         ::testing::Values(ConvolutionCase{32, 14, 4, 2, 1, 64, 3},
                                           ConvolutionCase{64, 7, 4, 2, 2, 128, 2},
                                           ConvolutionCase{2, 9, 3, 1, 0, 5, 1},
                                           ConvolutionCase{6, 8, 5, 2, 2, 33, 3},
                                           ConvolutionCase{34, 5, 3, 1, 1, 40, 2},
                                           ConvolutionCase{16, 14, 3, 2, 1, 32, 7}));

}  // namespace

namespace {

struct TransposedCase {
    int inChannels, side, outChannels, kernel, stride, pad, batch;
};

class ImplicitTransposedConvolution : public ::testing::TestWithParam<TransposedCase> {};

// The phases against the layer's fp32 forward pass (unfolded product + fold): every output
// written once, by the right taps. bf16 operands keep about 3 digits; a wrong tap or phase is
// off by the size of the values.
TEST_P(ImplicitTransposedConvolution, AgreesWithTheFp32LayerOnEveryPhase) {
    SKIP_WITHOUT_BF16();
    const TransposedCase c = GetParam();
    ConvTranspose2d layer(c.inChannels, c.outChannels, c.kernel, c.stride, c.pad);
    Random random(static_cast<std::uint64_t>(c.inChannels * 17 + c.outChannels + c.kernel));
    for (const Parameter& parameter : layer.parameters()) {
        for (float& v : *parameter.value) {
            v = static_cast<float>(random.uniform(-0.3, 0.3));
        }
    }
    Tensor input({c.batch, c.inChannels, c.side, c.side});
    for (std::size_t i = 0; i < input.size(); ++i) {
        input[i] = static_cast<float>(random.uniform());
    }
    Tensor exact;
    layer.forward(input, exact);
    activate(Activation::Relu, exact.data(), exact.data(), exact.size());
    const Shape out = exact.shape();
    ASSERT_TRUE(bf16::transposesImplicitly(
        {c.inChannels, c.side, c.side, c.outChannels, out.h, out.w, c.kernel, c.stride, c.pad}));
    const auto [fused, again] = calligraphy::testing::onOneThreadThenTwo([&] {
        Tensor output;
        layer.inferActivated(input, output, Precision::Bf16, Activation::Relu);
        return output;
    });
    ASSERT_EQ(fused.shape(), out);
    EXPECT_TRUE(sameBits(fused.data(), again.data(), fused.size()));
    double largest = 0, scale = 0;
    for (std::size_t i = 0; i < exact.size(); ++i) {
        largest = std::max(largest, std::abs(double{fused[i]} - exact[i]));
        scale = std::max(scale, std::abs(double{exact[i]}));
    }
    EXPECT_GT(scale, 0.1);
    EXPECT_LT(largest / scale, 1e-2);
}

// The decoder's two (4 → 7 with k3, 7 → 14 with k4), strides 1 to 3, pads 0 to 2, output
// channels short of, at and past a panel of 32.
INSTANTIATE_TEST_SUITE_P(
    Geometries, ImplicitTransposedConvolution,
    ::testing::Values(TransposedCase{128, 4, 64, 3, 2, 1, 3}, TransposedCase{64, 7, 32, 4, 2, 1, 2},
                      TransposedCase{2, 5, 16, 3, 1, 0, 1}, TransposedCase{6, 4, 33, 5, 2, 2, 3},
                      TransposedCase{4, 3, 40, 3, 3, 1, 2}, TransposedCase{34, 6, 17, 4, 2, 0, 5}));

}  // namespace
