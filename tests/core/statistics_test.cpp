// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <cmath>

#include "core/random.h"
#include "core/statistics.h"

using namespace calligraphy;

TEST(Statistics, QuantilesInterpolateLikeR) {
    const std::vector<double> values{7, 1, 3, 5};
    EXPECT_DOUBLE_EQ(median(values), 4.0);
    EXPECT_DOUBLE_EQ(quantile(values, 0.25), 2.5);  // R: quantile(c(1,3,5,7), .25) = 2.5
    EXPECT_DOUBLE_EQ(quantile(values, 0.0), 1.0);
    EXPECT_DOUBLE_EQ(quantile(values, 1.0), 7.0);
    EXPECT_TRUE(std::isnan(median({})));
}

TEST(Statistics, AverageRanksShareTies) {
    EXPECT_EQ(averageRanks({10, 20, 20, 5}), (std::vector<double>{2, 3.5, 3.5, 1}));
}

TEST(Statistics, AucCountsPairsAndHalfTies) {
    EXPECT_DOUBLE_EQ(rocAuc({0.9, 0.8}, {0.1, 0.2}), 1.0);
    EXPECT_DOUBLE_EQ(rocAuc({0.1, 0.2}, {0.9, 0.8}), 0.0);
    // Pairs (0.5 vs 0.5) tie: (1 + 0.5 + 1 + 1) / 4.
    EXPECT_DOUBLE_EQ(rocAuc({0.5, 0.9}, {0.5, 0.1}), 3.5 / 4);
}

TEST(Statistics, SpearmanOfMonotoneAndReversed) {
    EXPECT_NEAR(spearmanRho({1, 2, 3, 4}, {10, 20, 25, 100}), 1.0, 1e-12);
    EXPECT_NEAR(spearmanRho({1, 2, 3, 4}, {4, 3, 2, 1}), -1.0, 1e-12);
    // With ties: rank sums worked by hand give ρ = 14 / √280.
    EXPECT_NEAR(spearmanRho({0, 0, 1, 1, 2, 2}, {0.1, 0.3, 0.2, 0.5, 0.6, 0.9}),
                14 / std::sqrt(280.0), 1e-12);
}

TEST(Statistics, MannWhitneySeparatesShiftedSamplesOnly) {
    Random random(4);
    std::vector<double> a, b, c;
    for (int i = 0; i < 40; ++i) {
        a.push_back(random.normal());
        b.push_back(random.normal());
        c.push_back(random.normal() + 1.5);
    }
    EXPECT_GT(mannWhitneyPValue(a, b), 0.05);
    EXPECT_LT(mannWhitneyPValue(a, c), 1e-6);
    EXPECT_DOUBLE_EQ(mannWhitneyPValue({1, 1, 1}, {1, 1, 1}), 1.0);
    // Small exact case: {1,2,3} vs {4,5,6}, U = 0; normal approximation p ≈ 0.081.
    EXPECT_NEAR(mannWhitneyPValue({1, 2, 3}, {4, 5, 6}), 0.0809, 2e-3);
}
