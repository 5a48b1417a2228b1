// The independent stroke-type check recognises real strokes it has not seen (the training
// split's real strokes against the test split's references), and the diversity measure.

#include <gtest/gtest.h>

#include <cstdio>

#include "learning/stroke_type_check.h"
#include "strokes/dataset_file.h"
#include "strokes/training_sets.h"

using namespace calligraphy;

TEST(StrokeTypeCheck, RecognisesUnseenRealStrokesOfEveryClass) {
    const StrokeDataset& dataset = defaultDataset();
    const StrokeTypeCheck check(dataset, 120);
    EXPECT_GT(check.referenceCount(), 9u * 20u);
    double total = 0;
    for (const StrokeClassInfo& info : strokeClassTable()) {
        const ClassSelection selection = selectClassSamples(dataset, info.stroke);
        std::vector<SampleSpec> real(
            selection.train.begin(),
            selection.train.begin() +
                static_cast<std::ptrdiff_t>(std::min<std::size_t>(30, selection.realTrainCount())));
        const double rate = check.recognitionRate(renderSamples(dataset, real), info.stroke);
        std::printf("%-13s %.2f\n", std::string(info.id).c_str(), rate);
        total += rate;
        EXPECT_GE(rate, 0.8) << info.id;  // chance is 1/9
    }
    EXPECT_GE(total / 9.0, 0.9);
}

TEST(StrokeTypeCheck, PairwiseDifference) {
    GrayImage a(28, 28, 0.0f), b(28, 28, 0.0f);
    b.pixels.assign(b.pixels.size(), 1.0f);
    EXPECT_EQ(meanPairwiseDifference({a, a, a}), 0.0);
    EXPECT_DOUBLE_EQ(meanPairwiseDifference({a, b}), 1.0);
    EXPECT_NEAR(meanPairwiseDifference({a, a, b}), 2.0 / 3.0, 1e-12);
    EXPECT_EQ(meanPairwiseDifference({a}), 0.0);
}
