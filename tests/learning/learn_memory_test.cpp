// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include "core/errors.h"
#include "learning/learn_memory.h"
#include "support/test_files.h"

using namespace calligraphy;
using calligraphy::testing::contains;
using calligraphy::testing::errorMessage;

TEST(LearnMemory, ThePapersSettingsNeedLittle) {
    const LearnSettings paper;  // Np = 60, l = 8, G = 2000
    const LearnMemoryEstimate estimate = estimateLearnMemory(paper);
    EXPECT_EQ(estimate.strokesPerGeneration, 960u);
    EXPECT_LT(estimate.bytes, 64u << 20);
    EXPECT_NO_THROW(checkLearnMemory(paper, 1ull << 30));
}

TEST(LearnMemory, GrowsWithNpTimesL) {
    LearnSettings a, b;
    b.populationSize = 2 * a.populationSize;
    EXPECT_GT(estimateLearnMemory(b).bytes, estimateLearnMemory(a).bytes * 19 / 10);
}

TEST(LearnMemory, TooMuchIsRefusedWithTheFigure) {
    LearnSettings huge;
    huge.populationSize = 100000;
    huge.samples = 100000;
    const std::string message =
        errorMessage<InputError>([&] { checkLearnMemory(huge, 8ull << 30); });
    EXPECT_TRUE(contains(message, "Np = 100000 and l = 100000 needs about")) << message;
    EXPECT_TRUE(contains(message, "TiB")) << message;
    EXPECT_TRUE(contains(message, "20000000000 strokes")) << message;
    EXPECT_TRUE(contains(message, "8.0 GiB")) << message;
    EXPECT_GT(usableMemoryBytes(), 0u);
}
