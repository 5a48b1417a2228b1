// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/errors.h"
#include "evaluation/autoencoder.h"
#include "evaluation/stroke_evaluator.h"
#include "evaluation/stroke_score.h"
#include "nn/gemm.h"

using namespace calligraphy;

TEST(AutoEncoder, ShapesOfTableOne) {
    AutoEncoder autoEncoder;
    nn::Sequential& network = autoEncoder.network();
    // Output shape after each layer that Table 1 lists (our reading of it).
    const std::vector<std::pair<std::size_t, nn::Shape>> expected{
        {0, {2, 32, 14, 14}}, {2, {2, 64, 7, 7}},    {4, {2, 128, 4, 4}},   {6, {2, 1024, 1, 1}},
        {8, {2, 512, 1, 1}},  {10, {2, 1024, 1, 1}}, {12, {2, 2048, 1, 1}}, {14, {2, 128, 4, 4}},
        {15, {2, 64, 7, 7}},  {17, {2, 32, 14, 14}}, {19, {2, 1, 28, 28}},
    };
    nn::Tensor input({2, 1, 28, 28}, 0.5f);
    autoEncoder.initialize(3);
    network.forward(input);
    for (const auto& [layer, shape] : expected) {
        EXPECT_EQ(network.activation(layer + 1).shape(), shape) << network.layer(layer).describe();
    }
    EXPECT_EQ(network.parameterCount(), AutoEncoder::kParameterCount);
    EXPECT_EQ(network.parameterCount(), 5519169u);
}

// Scoring uses the inference pass (elementwise layers in place, no activations kept): it must
// give exactly what training's forward pass gives, and leave its input alone.
TEST(AutoEncoder, InferenceEqualsTheTrainingForwardPass) {
    AutoEncoder autoEncoder;
    autoEncoder.initialize(5);
    nn::Tensor input({3, 1, 28, 28}, 0.0f);
    for (std::size_t i = 0; i < input.size(); ++i) {
        input.data()[i] = static_cast<float>((i * 7919) % 101) / 100.0f;
    }
    const nn::Tensor copy = input;
    const nn::Tensor trained = autoEncoder.network().forward(input);
    const nn::Tensor& inferred = autoEncoder.reconstruct(input);
    ASSERT_EQ(inferred.shape(), trained.shape());
    EXPECT_TRUE(std::equal(trained.data(), trained.data() + trained.size(), inferred.data()));
    EXPECT_TRUE(std::equal(copy.data(), copy.data() + copy.size(), input.data()));
}

TEST(AutoEncoder, InitialisationIsSeeded) {
    AutoEncoder a, b, c;
    a.initialize(7);
    b.initialize(7);
    c.initialize(8);
    const auto pa = a.network().parameters(), pb = b.network().parameters(),
               pc = c.network().parameters();
    for (std::size_t i = 0; i < pa.size(); ++i) {
        EXPECT_EQ(*pa[i].value, *pb[i].value);
    }
    EXPECT_NE(*pa[0].value, *pc[0].value);
    // He initialisation of the first layer: N(0, 2/16), so the sample spread is near 0.35.
    double sum = 0, squares = 0;
    for (const float w : *pa[2].value) {  // conv2's weights: 32 768 of them
        sum += w;
        squares += static_cast<double>(w) * w;
    }
    const double n = static_cast<double>(pa[2].value->size());
    EXPECT_NEAR(std::sqrt(squares / n - (sum / n) * (sum / n)), std::sqrt(2.0 / (32 * 16)), 0.005);
}

TEST(StrokeScore, IsTheCosineOfImageAndReconstruction) {
    const std::vector<float> x{0, 1, 0.5f, 0}, same{0, 2, 1, 0}, orthogonal{1, 0, 0, 1};
    EXPECT_NEAR(strokeScore(x.data(), x.data(), 4), 1.0, 1e-6);
    EXPECT_NEAR(strokeScore(x.data(), same.data(), 4), 1.0, 1e-6);  // scale-free
    EXPECT_NEAR(strokeScore(x.data(), orthogonal.data(), 4), 0.0, 1e-12);
    const std::vector<float> black(4, 0.0f);
    EXPECT_EQ(strokeScore(black.data(), black.data(), 4), 0.0);  // α keeps it finite
    const std::vector<float> half{0, 1, 1, 0};
    EXPECT_NEAR(strokeScore(x.data(), half.data(), 4), 1.5 / (std::sqrt(1.25) * std::sqrt(2.0)),
                1e-6);
}

TEST(StrokeEvaluator, ScoresDoNotDependOnTheThreadCountOrBatching) {
    StrokeEvaluator evaluator(StrokeClass::Na);
    evaluator.autoEncoder().initialize(5);
    std::vector<GrayImage> images;
    for (int i = 0; i < 70; ++i) {
        GrayImage image(28, 28, 0.0f);
        for (int y = 4; y < 24; ++y) {
            image.at((y + i) % 28, y) = 1.0f;
        }
        images.push_back(image);
    }
    const std::vector<double> together = evaluator.score(images);
    const std::vector<double> alone = evaluator.score({images[42]});
    EXPECT_NEAR(alone[0], together[42], 1e-6) << "batching changed a score";
    for (const double score : together) {
        EXPECT_GE(score, 0.0);
        EXPECT_LE(score, 1.0);
    }
    setenv("CALLIGRAPHY_THREADS", "1", 1);
    const std::vector<double> single = evaluator.score(images);
    unsetenv("CALLIGRAPHY_THREADS");
    EXPECT_EQ(single, together) << "thread count changed a score (" << nn::gemmBackend() << ")";
}

TEST(StrokeEvaluator, RejectsImagesItCannotScore) {
    StrokeEvaluator evaluator(StrokeClass::Heng);
    evaluator.autoEncoder().initialize(1);
    EXPECT_THROW(evaluator.score({GrayImage(28, 27)}), InputError);
    GrayImage nan(28, 28);
    nan.at(3, 3) = std::nanf("");
    try {
        evaluator.score({GrayImage(28, 28), nan});
        FAIL();
    } catch (const InputError& error) {
        EXPECT_NE(std::string(error.what()).find("image 1 has a NaN"), std::string::npos)
            << error.what();
    }
}
