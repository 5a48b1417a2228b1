// SPDX-License-Identifier: Apache-2.0
// The bf16 inference path (nn/bf16_gemm.h, nn/precision.h): the kernel's products against an
// exact reference on every edge of its tiling, its rounding, its independence from the thread
// count, the layers' bf16 passes against fp32, repacking after the weights change, and the
// CALLIGRAPHY_PRECISION switch. Skipped on a CPU without AVX512_BF16.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "core/errors.h"
#include "core/random.h"
#include "nn/bf16_gemm.h"
#include "nn/conv2d.h"
#include "nn/conv_transpose2d.h"
#include "nn/dense.h"
#include "nn/precision.h"
#include "support/thread_count.h"

using namespace calligraphy;
using namespace calligraphy::nn;

namespace {

// Values of the form j/8 with |j| ≤ 16 are exact in bf16, and so are their products and sums
// of a few hundred of them in fp32: the kernel must then match double arithmetic exactly.
std::vector<float> exactValues(std::size_t count, Random& random) {
    std::vector<float> values(count);
    for (float& value : values) {
        value = static_cast<float>(static_cast<int>(random.below(33)) - 16) / 8.0f;
    }
    return values;
}

struct Shape3 {
    int m, n, k;
};

class Bf16Product : public ::testing::TestWithParam<Shape3> {};

TEST_P(Bf16Product, MatchesExactArithmeticOnEveryTilingEdge) {
    SKIP_WITHOUT_BF16();
    const auto [m, n, k] = GetParam();
    Random random(static_cast<std::uint64_t>(m * 10007 + n * 101 + k));
    for (const bool transposeA : {false, true}) {
        for (const bool transposeB : {false, true}) {
            for (const float beta : {0.0f, 1.0f}) {
                const std::vector<float> a = exactValues(static_cast<std::size_t>(m) * k, random);
                const std::vector<float> b = exactValues(static_cast<std::size_t>(k) * n, random);
                const std::vector<float> start =
                    exactValues(static_cast<std::size_t>(m) * n, random);
                bf16::WordBuffer packedA, packedB;
                const int pairs =
                    bf16::packRows(a.data(), transposeA ? m : k, transposeA, m, k, packedA);
                EXPECT_EQ(pairs, (k + 1) / 2);
                bf16::packPanels(b.data(), transposeB ? k : n, transposeB, k, n, packedB);
                std::vector<float> c = start;
                bf16::multiply(m, n, pairs, packedA.data(), packedB.data(), beta, c.data(), n);
                for (int i = 0; i < m; ++i) {
                    for (int j = 0; j < n; ++j) {
                        double sum = beta * start[static_cast<std::size_t>(i) * n + j];
                        for (int l = 0; l < k; ++l) {
                            const float x = transposeA ? a[static_cast<std::size_t>(l) * m + i]
                                                       : a[static_cast<std::size_t>(i) * k + l];
                            const float y = transposeB ? b[static_cast<std::size_t>(j) * k + l]
                                                       : b[static_cast<std::size_t>(l) * n + j];
                            sum += static_cast<double>(x) * y;
                        }
                        ASSERT_EQ(c[static_cast<std::size_t>(i) * n + j], sum)
                            << "C[" << i << "][" << j << "] of " << m << "×" << k << "·" << k << "×"
                            << n << (transposeA ? " Aᵀ" : "") << (transposeB ? " Bᵀ" : "")
                            << " beta " << beta;
                    }
                }
            }
        }
    }
}

// Row tiles of 8, panels of 32 columns, pairs along K: one short of, at and one past each.
INSTANTIATE_TEST_SUITE_P(Shapes, Bf16Product,
                         ::testing::Values(Shape3{1, 1, 1}, Shape3{1, 17, 2}, Shape3{7, 31, 3},
                                           Shape3{8, 32, 64}, Shape3{9, 33, 65},
                                           Shape3{17, 100, 31}, Shape3{24, 64, 130},
                                           Shape3{3, 1, 257}));

TEST(Bf16Rounding, RoundsToNearestEven) {
    SKIP_WITHOUT_BF16();
    // bf16 keeps 8 significant bits: around 1 its step is 2⁻⁷.
    const float values[] = {1.0f + 0x1p-8f,             // halfway: to even, 1
                            1.0f + 3 * 0x1p-8f,         // halfway: to even, 1 + 2⁻⁵
                            1.0f + 0x1p-8f + 0x1p-20f,  // above halfway: up, 1 + 2⁻⁷
                            -2.5f};                     // exact
    bf16::WordBuffer words;
    ASSERT_EQ(bf16::packRows(values, 4, false, 1, 4, words), 2);
    const auto high = [](float v) {
        std::uint32_t bits;
        std::memcpy(&bits, &v, sizeof bits);
        return bits >> 16;
    };
    EXPECT_EQ(words[0] & 0xFFFFu, high(1.0f));
    EXPECT_EQ(words[0] >> 16, high(1.0f + 0x1p-6f));
    EXPECT_EQ(words[1] & 0xFFFFu, high(1.0f + 0x1p-7f));
    EXPECT_EQ(words[1] >> 16, high(-2.5f));
}

TEST(Bf16Product, SameBitsOnOneThreadAsOnTwo) {
    SKIP_WITHOUT_BF16();
    Random random(5);
    const int m = 72, n = 700, k = 301;
    std::vector<float> a(static_cast<std::size_t>(m) * k), b(static_cast<std::size_t>(k) * n);
    for (float& v : a)
        v = static_cast<float>(random.uniform(-1, 1));
    for (float& v : b)
        v = static_cast<float>(random.uniform(-1, 1));
    bf16::WordBuffer packedA, packedB;
    const int pairs = bf16::packRows(a.data(), k, false, m, k, packedA);
    bf16::packPanels(b.data(), n, false, k, n, packedB);
    const auto product = [&] {
        std::vector<float> c(static_cast<std::size_t>(m) * n);
        bf16::multiply(m, n, pairs, packedA.data(), packedB.data(), 0.0f, c.data(), n);
        return c;
    };
    const auto [one, two] = calligraphy::testing::onOneThreadThenTwo(product);
    EXPECT_EQ(0, std::memcmp(one.data(), two.data(), one.size() * sizeof(float)));
}

template <typename LayerType>
double largestRelativeDifference(LayerType& layer, const nn::Shape& shape, Random& random) {
    for (const Parameter& parameter : layer.parameters()) {
        for (float& v : *parameter.value)
            v = static_cast<float>(random.uniform(-0.2, 0.2));
    }
    Tensor input(shape);
    for (std::size_t i = 0; i < input.size(); ++i)
        input[i] = static_cast<float>(random.uniform());
    Tensor exact, rounded;
    layer.forward(input, exact);
    layer.infer(input, rounded, Precision::Bf16);
    EXPECT_EQ(rounded.shape(), exact.shape());
    double largest = 0, scale = 0;
    for (std::size_t i = 0; i < exact.size(); ++i) {
        largest = std::max(largest, std::abs(double{rounded[i]} - exact[i]));
        scale = std::max(scale, std::abs(double{exact[i]}));
    }
    return largest / scale;
}

// bf16 keeps about 3 significant digits; sums of hundreds of rounded products then differ
// from fp32 by well under 1 % of the output's range. A wrong index is off by order 1.
TEST(Bf16Layers, InferAgreesWithTheFp32Forward) {
    SKIP_WITHOUT_BF16();
    Random random(11);
    Conv2d convolution(32, 64, 4, 2, 1);
    EXPECT_LT(largestRelativeDifference(convolution, {3, 32, 14, 14}, random), 1e-2);
    Dense dense(2048, 1024);
    EXPECT_LT(largestRelativeDifference(dense, {5, 2048, 1, 1}, random), 1e-2);
    ConvTranspose2d transposed(128, 64, 3, 2, 1);
    EXPECT_LT(largestRelativeDifference(transposed, {3, 128, 4, 4}, random), 1e-2);
}

TEST(Bf16Layers, NewWeightsArePackedAgain) {
    SKIP_WITHOUT_BF16();
    Dense dense(64, 40);
    Random random(2);
    // The first bf16 pass packs these weights; writing new ones through parameters() (as an
    // optimiser or a model file does) must reach the next bf16 pass.
    EXPECT_LT(largestRelativeDifference(dense, {2, 64, 1, 1}, random), 1e-2);
    EXPECT_LT(largestRelativeDifference(dense, {2, 64, 1, 1}, random), 1e-2);
}

TEST(ScoringPrecision, FollowsTheEnvironmentAndRefusesNonsense) {
    ::setenv("CALLIGRAPHY_PRECISION", "fp32", 1);
    EXPECT_EQ(scoringPrecision(), Precision::Fp32);
    ::setenv("CALLIGRAPHY_PRECISION", "half", 1);
    try {
        scoringPrecision();
        ADD_FAILURE() << "no error for CALLIGRAPHY_PRECISION=half";
    } catch (const InputError& error) {
        EXPECT_NE(std::string(error.what()).find("CALLIGRAPHY_PRECISION=half"), std::string::npos)
            << error.what();
    }
    ::setenv("CALLIGRAPHY_PRECISION", "bf16", 1);
    if (bf16::cpuSupported()) {
        EXPECT_EQ(scoringPrecision(), Precision::Bf16);
    } else {
        EXPECT_THROW(scoringPrecision(), InputError);
    }
    ::unsetenv("CALLIGRAPHY_PRECISION");
    EXPECT_EQ(scoringPrecision(), bf16::cpuSupported() ? Precision::Bf16 : Precision::Fp32);
}

}  // namespace
