// SPDX-License-Identifier: Apache-2.0
// Every backward pass against central finite differences (tiny-dnn's gradient_check): random
// inputs, weights and upstream gradients R; the loss is L = Σ R ⊙ layer(x). Probes are random
// entries of the input, the weights and the biases.

#include <gtest/gtest.h>

#include <cmath>

#include "core/random.h"
#include "nn/activations.h"
#include "nn/conv2d.h"
#include "nn/conv_transpose2d.h"
#include "nn/dense.h"
#include "nn/loss.h"
#include "nn/sequential.h"

using namespace calligraphy;
using namespace calligraphy::nn;

namespace {

template <typename Buffer>
void randomize(Buffer& values, Random& random, double scale = 1.0) {
    for (float& value : values) {
        value = static_cast<float>(scale * random.uniform(-1, 1));
    }
}

double weightedSum(const Tensor& output, const Tensor& weights) {
    double sum = 0;
    for (std::size_t i = 0; i < output.size(); ++i) {
        sum += static_cast<double>(output[i]) * weights[i];
    }
    return sum;
}

// Float32 arithmetic with steps of 1e-2 on values of order 1 leaves differences good to about
// 1e-3 relative; a wrong gradient is off by order 1. 2e-2 separates the two.
constexpr double kTolerance = 2e-2;
constexpr float kStep = 1e-2f;

::testing::AssertionResult close(double analytic, double numeric) {
    const double scale = std::max({std::abs(analytic), std::abs(numeric), 1e-2});
    if (std::abs(analytic - numeric) / scale <= kTolerance) {
        return ::testing::AssertionSuccess();
    }
    return ::testing::AssertionFailure() << "analytic " << analytic << " vs numeric " << numeric;
}

// Checks dL/dx and dL/dθ of one layer on a random batch. `avoidKinks` keeps inputs away from
// ReLU's kink, where a finite difference straddles two slopes.
void checkLayer(Layer& layer, const Shape& inputShape, std::uint64_t seed,
                bool avoidKinks = false) {
    Random random(seed);
    Tensor input(inputShape);
    randomize(input.values(), random);
    if (avoidKinks) {
        for (float& value : input.values()) {
            if (std::abs(value) < 4 * kStep) {
                value = value < 0 ? -0.5f : 0.5f;
            }
        }
    }
    for (Parameter& parameter : layer.parameters()) {
        randomize(*parameter.value, random, 0.5);
        std::fill(parameter.gradient->begin(), parameter.gradient->end(), 0.0f);
    }
    Tensor output;
    layer.forward(input, output);
    ASSERT_EQ(output.shape(), layer.outputShape(inputShape));
    Tensor upstream(output.shape());
    randomize(upstream.values(), random);
    Tensor gradInput;
    layer.backward(input, output, upstream, gradInput);
    ASSERT_EQ(gradInput.shape(), inputShape);

    auto loss = [&] {
        Tensor probe;
        layer.forward(input, probe);
        return weightedSum(probe, upstream);
    };
    auto numeric = [&](float& value) {
        const float saved = value;
        value = saved + kStep;
        const double plus = loss();
        value = saved - kStep;
        const double minus = loss();
        value = saved;
        return (plus - minus) / (2.0 * kStep);
    };
    for (int probe = 0; probe < 40; ++probe) {
        const std::size_t i = random.below(input.size());
        EXPECT_TRUE(close(gradInput[i], numeric(input[i]))) << layer.describe() << " input " << i;
    }
    for (Parameter& parameter : layer.parameters()) {
        for (int probe = 0; probe < 40; ++probe) {
            const std::size_t i = random.below(parameter.value->size());
            const double analytic = (*parameter.gradient)[i];
            EXPECT_TRUE(close(analytic, numeric((*parameter.value)[i])))
                << layer.describe() << " " << parameter.name << " " << i;
        }
    }
}

}  // namespace

TEST(GradientCheck, Conv2dTableOneGeometries) {
    Conv2d first(1, 4, 4, 2, 1);  // 28 → 14
    checkLayer(first, {2, 1, 28, 28}, 1);
    Conv2d third(3, 5, 4, 2, 2);  // 7 → 4, the padding-2 reading of Table 1
    checkLayer(third, {3, 3, 7, 7}, 2);
    Conv2d plain(2, 3, 3, 1, 0);
    checkLayer(plain, {2, 2, 5, 6}, 3);
}

TEST(GradientCheck, ConvTranspose2dTableOneGeometries) {
    ConvTranspose2d first(5, 3, 3, 2, 1);  // 4 → 7
    checkLayer(first, {2, 5, 4, 4}, 4);
    ConvTranspose2d last(3, 1, 4, 2, 1);  // 14 → 28
    checkLayer(last, {2, 3, 14, 14}, 5);
    EXPECT_EQ(first.outputShape({1, 5, 4, 4}), (Shape{1, 3, 7, 7}));
}

TEST(GradientCheck, Dense) {
    Dense dense(12, 7);
    checkLayer(dense, {3, 3, 2, 2}, 6);  // flattens a 3×2×2 map
}

TEST(GradientCheck, Activations) {
    ReLU relu;
    checkLayer(relu, {2, 3, 4, 4}, 7, /*avoidKinks=*/true);
    Sigmoid sigmoid;
    checkLayer(sigmoid, {2, 3, 4, 4}, 8);
    Reshape reshape(2, 3, 2);
    checkLayer(reshape, {2, 12, 1, 1}, 9);
}

TEST(GradientCheck, MseLossMatchesEquationThree) {
    Random random(10);
    Tensor prediction({3, 1, 4, 4}), target({3, 1, 4, 4});
    randomize(prediction.values(), random);
    randomize(target.values(), random);
    Tensor gradient;
    const double loss = mseLoss(prediction, target, &gradient);
    double expected = 0;
    for (std::size_t i = 0; i < prediction.size(); ++i) {
        expected += std::pow(static_cast<double>(prediction[i]) - target[i], 2);
    }
    EXPECT_NEAR(loss, expected / (2 * 3), 1e-6);
    for (int probe = 0; probe < 10; ++probe) {
        const std::size_t i = random.below(prediction.size());
        const float saved = prediction[i];
        prediction[i] = saved + kStep;
        const double plus = mseLoss(prediction, target);
        prediction[i] = saved - kStep;
        const double minus = mseLoss(prediction, target);
        prediction[i] = saved;
        EXPECT_TRUE(close(gradient[i], (plus - minus) / (2 * kStep)));
    }
    EXPECT_THROW(mseLoss(prediction, Tensor({3, 1, 4, 5})), std::invalid_argument);
}

TEST(GradientCheck, SoftmaxCrossEntropy) {
    Random random(11);
    Tensor logits({4, 5, 1, 1});
    randomize(logits.values(), random, 3.0);
    const std::vector<int> labels = {0, 4, 2, 2};
    Tensor gradient;
    const double loss = softmaxCrossEntropyLoss(logits, labels, &gradient);
    double expected = 0;
    for (int i = 0; i < 4; ++i) {
        double sum = 0;
        for (int k = 0; k < 5; ++k) {
            sum += std::exp(static_cast<double>(logits.item(i)[k]));
        }
        expected -= std::log(std::exp(static_cast<double>(logits.item(i)[labels[i]])) / sum);
    }
    EXPECT_NEAR(loss, expected / 4, 1e-6);
    for (std::size_t i = 0; i < logits.size(); ++i) {
        const float saved = logits[i];
        logits[i] = saved + kStep;
        const double plus = softmaxCrossEntropyLoss(logits, labels);
        logits[i] = saved - kStep;
        const double minus = softmaxCrossEntropyLoss(logits, labels);
        logits[i] = saved;
        EXPECT_TRUE(close(gradient[i], (plus - minus) / (2 * kStep))) << "logit " << i;
    }
    // Huge logits neither overflow nor lose the answer.
    Tensor large({1, 3, 1, 1});
    large[0] = 1000.0f;
    large[1] = -1000.0f;
    large[2] = 0.0f;
    EXPECT_NEAR(softmaxCrossEntropyLoss(large, {0}), 0.0, 1e-9);
    EXPECT_THROW(softmaxCrossEntropyLoss(large, {3}), std::invalid_argument);
    EXPECT_THROW(softmaxCrossEntropyLoss(large, {0, 1}), std::invalid_argument);
}

TEST(GradientCheck, WholeSequentialChain) {
    // A miniature of Table 1, end to end through the chain rule.
    Sequential network;
    network.add(std::make_unique<Conv2d>(1, 3, 4, 2, 1));
    network.add(std::make_unique<Sigmoid>());
    network.add(std::make_unique<Dense>(3 * 4 * 4, 6));
    network.add(std::make_unique<Sigmoid>());
    network.add(std::make_unique<Dense>(6, 2 * 2 * 2));
    network.add(std::make_unique<Reshape>(2, 2, 2));
    network.add(std::make_unique<ConvTranspose2d>(2, 1, 4, 2, 1));
    network.add(std::make_unique<Sigmoid>());
    ASSERT_EQ(network.outputShape({2, 1, 8, 8}), (Shape{2, 1, 4, 4}));
    Random random(11);
    for (Parameter& parameter : network.parameters()) {
        randomize(*parameter.value, random, 0.5);
    }
    Tensor input({2, 1, 8, 8}), target({2, 1, 4, 4});
    randomize(input.values(), random);
    randomize(target.values(), random);
    network.zeroGradients();
    Tensor gradient;
    mseLoss(network.forward(input), target, &gradient);
    network.backward(gradient);
    for (Parameter& parameter : network.parameters()) {
        for (int probe = 0; probe < 10; ++probe) {
            const std::size_t i = random.below(parameter.value->size());
            float& value = (*parameter.value)[i];
            const float saved = value;
            value = saved + kStep;
            const double plus = mseLoss(network.forward(input), target);
            value = saved - kStep;
            const double minus = mseLoss(network.forward(input), target);
            value = saved;
            EXPECT_TRUE(close((*parameter.gradient)[i], (plus - minus) / (2 * kStep)))
                << parameter.name;
        }
    }
}

TEST(GradientCheck, ShapeMismatchesAreNamed) {
    Conv2d conv(2, 3, 4, 2, 1);
    try {
        conv.outputShape({1, 3, 8, 8});
        FAIL();
    } catch (const std::invalid_argument& error) {
        EXPECT_NE(std::string(error.what()).find("conv2d 2->3"), std::string::npos) << error.what();
    }
    Dense dense(10, 2);
    EXPECT_THROW(dense.outputShape({1, 11, 1, 1}), std::invalid_argument);
}
