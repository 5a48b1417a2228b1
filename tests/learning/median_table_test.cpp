// SPDX-License-Identifier: Apache-2.0
// The class fitness's direction measure on eight medians at once (learning/median_table.h)
// against the same measure a median at a time, written out here: the learner's results must
// not depend on the CPU's vector width.

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "core/random.h"
#include "learning/median_table.h"
#include "learning/stroke_priors.h"
#include "strokes/dataset_file.h"

using namespace calligraphy;

namespace {

PathShape randomShape(Random& random) {
    PathShape shape;
    for (int i = 0; i < kShapePoints; ++i) {
        shape.x.push_back(random.uniform(-0.5, 0.5));
        shape.y.push_back(random.uniform(-0.5, 0.5));
    }
    return shape;
}

double summedDistance(const PathShape& a, const PathShape& b, bool reversed) {
    double sum = 0;
    for (int i = 0; i < kShapePoints; ++i) {
        const auto k = static_cast<std::size_t>(i);
        const auto j = static_cast<std::size_t>(reversed ? kShapePoints - 1 - i : i);
        const double dx = a.x[k] - b.x[j], dy = a.y[k] - b.y[j];
        sum += std::sqrt(dx * dx + dy * dy);
    }
    return sum;
}

double agreementOneByOne(const PathShape& shape, const std::vector<PathShape>& medians) {
    int forwards = 0;
    for (const PathShape& median : medians) {
        forwards += summedDistance(shape, median, false) <= summedDistance(shape, median, true);
    }
    return static_cast<double>(forwards) / static_cast<double>(medians.size());
}

}  // namespace

TEST(MedianTable, CountsWhatAMedianAtATimeCountsForAnyNumberOfMedians) {
    Random random(20261218);
    for (const std::size_t count : {1u, 7u, 8u, 9u, 16u, 120u}) {
        std::vector<PathShape> medians;
        for (std::size_t m = 0; m < count; ++m) {
            medians.push_back(randomShape(random));
        }
        const MedianTable table(medians);
        EXPECT_EQ(table.size(), count);
        for (int trial = 0; trial < 200; ++trial) {
            const PathShape shape = randomShape(random);
            ASSERT_EQ(table.directionAgreement(shape), agreementOneByOne(shape, medians))
                << count << " medians, trial " << trial;
        }
    }
}

TEST(MedianTable, ARealClassFollowedForwardsAndBackwards) {
    const StrokePriors priors = measureStrokePriors(defaultDataset(), StrokeClass::Heng);
    ASSERT_FALSE(priors.medians.empty());
    const MedianTable table(priors.medians);
    std::size_t forwards = 0;
    for (const PathShape& median : priors.medians) {
        const PathShape reversed{{median.x.rbegin(), median.x.rend()},
                                 {median.y.rbegin(), median.y.rend()}};
        EXPECT_EQ(table.directionAgreement(median), agreementOneByOne(median, priors.medians));
        EXPECT_EQ(table.directionAgreement(reversed), agreementOneByOne(reversed, priors.medians));
        forwards += table.directionAgreement(median) > table.directionAgreement(reversed);
    }
    // 横 is written left to right; the dataset holds a stray median or two the other way.
    EXPECT_GE(forwards, priors.medians.size() * 95 / 100);
}

TEST(MedianTable, ATieCountsForwardsAndNoMediansAgreeFully) {
    Random random(7);
    PathShape palindrome = randomShape(random);  // point i = point 15 − i: every sum a tie
    for (int i = 0; i < kShapePoints / 2; ++i) {
        const auto k = static_cast<std::size_t>(i), mirror = static_cast<std::size_t>(15 - i);
        palindrome.x[mirror] = palindrome.x[k];
        palindrome.y[mirror] = palindrome.y[k];
    }
    const PathShape shape = randomShape(random);
    EXPECT_EQ(MedianTable({palindrome}).directionAgreement(shape), 1.0);
    EXPECT_EQ(MedianTable().directionAgreement(shape), 1.0);
}

TEST(MedianTable, RefusesShapesOfAnotherLength) {
    Random random(3);
    PathShape short_ = randomShape(random);
    short_.x.pop_back();
    short_.y.pop_back();
    EXPECT_THROW(MedianTable({short_}), std::invalid_argument);
    EXPECT_THROW(MedianTable({randomShape(random)}).directionAgreement(short_),
                 std::invalid_argument);
}
