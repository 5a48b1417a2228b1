// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <cmath>

#include "nn/adam.h"

using namespace calligraphy::nn;

TEST(Adam, MinimisesAConvexQuadratic) {
    // f(θ) = Σ a_i (θ_i − c_i)², badly conditioned (a from 0.01 to 100).
    std::vector<float> theta(8, 0.0f), gradient(8, 0.0f);
    const std::vector<float> a{0.01f, 0.1f, 1, 10, 100, 3, 0.3f, 30};
    const std::vector<float> c{1, -2, 3, -4, 5, -0.5f, 0.25f, 2};
    Adam adam({{"theta", {1, 8, 1, 1}, &theta, &gradient}}, {0.05f});
    for (int step = 0; step < 3000; ++step) {
        for (std::size_t i = 0; i < theta.size(); ++i) {
            gradient[i] = 2 * a[i] * (theta[i] - c[i]);
        }
        adam.step();
    }
    for (std::size_t i = 0; i < theta.size(); ++i) {
        EXPECT_NEAR(theta[i], c[i], 0.02) << i;
    }
    EXPECT_EQ(adam.steps(), 3000);
}

TEST(Adam, FirstStepMovesEachParameterByTheLearningRate) {
    // With bias correction, the first update is −α·sign(g) (Kingma & Ba, §3).
    std::vector<float> theta{0, 0, 0}, gradient{5, -0.001f, 300};
    Adam adam({{"theta", {1, 3, 1, 1}, &theta, &gradient}}, {0.01f});
    adam.step();
    EXPECT_NEAR(theta[0], -0.01f, 1e-5);
    EXPECT_NEAR(theta[1], 0.01f, 1e-4);
    EXPECT_NEAR(theta[2], -0.01f, 1e-5);
}

TEST(Adam, RejectsBadSettingsByName) {
    std::vector<float> theta(1), gradient(1);
    try {
        Adam({{"theta", {1, 1, 1, 1}, &theta, &gradient}}, {-1.0f});
        FAIL();
    } catch (const std::invalid_argument& error) {
        EXPECT_NE(std::string(error.what()).find("learning rate"), std::string::npos);
    }
    AdamOptions badBeta;
    badBeta.beta1 = 1.0f;
    EXPECT_THROW(Adam({{"theta", {1, 1, 1, 1}, &theta, &gradient}}, badBeta),
                 std::invalid_argument);
}
