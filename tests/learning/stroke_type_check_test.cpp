// SPDX-License-Identifier: Apache-2.0
// The independent stroke-type check recognises real strokes it has not seen (the training
// split's real strokes against the test split's references), and the diversity measure.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/random.h"

#include "learning/learning_run_folder.h"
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

    // What is no stroke at all is no class: a filled box, a ring, noise.
    GrayImage box(28, 28, 0.0f), ring(28, 28, 0.0f), noise(28, 28, 0.0f);
    Random random(5);
    for (int y = 0; y < 28; ++y) {
        for (int x = 0; x < 28; ++x) {
            const double r = std::hypot(x - 13.5, y - 13.5);
            box.at(x, y) = (x >= 4 && x < 24 && y >= 4 && y < 24) ? 1.0f : 0.0f;
            ring.at(x, y) = (r > 8 && r < 11) ? 1.0f : 0.0f;
            noise.at(x, y) = static_cast<float>(random.uniform());
        }
    }
    for (const auto& found : check.classify({box, ring, noise})) {
        EXPECT_FALSE(found.has_value()) << strokeClassInfo(*found).id;
    }
}

TEST(StrokeTypeCheck, PairwiseDifference) {
    GrayImage a(28, 28, 0.0f), b(28, 28, 0.0f);
    b.pixels.assign(b.pixels.size(), 1.0f);
    EXPECT_EQ(meanPairwiseDifference({a, a, a}), 0.0);
    EXPECT_DOUBLE_EQ(meanPairwiseDifference({a, b}), 1.0);
    EXPECT_NEAR(meanPairwiseDifference({a, a, b}), 2.0 / 3.0, 1e-12);
    EXPECT_EQ(meanPairwiseDifference({a}), 0.0);
}

// What the gallery was taken for, as learn, the report and summary.json say it.
TEST(LearningQuality, MisreadingsAreListedMostFrequentFirst) {
    LearningQuality quality;
    quality.readAs["hengxiegou"] = 3;
    quality.readAs["hengzhegou"] = 20;
    quality.readAs["unrecognised"] = 2;
    EXPECT_EQ(describeMisreadings(quality, StrokeClass::HengXieGou),
              "横折钩 hengzhegou 20, unrecognised 2");
    EXPECT_EQ(describeMisreadings(quality, StrokeClass::HengZheGou),
              "横斜钩 hengxiegou 3, unrecognised 2");
    LearningQuality perfect;
    perfect.readAs["na"] = 25;
    EXPECT_EQ(describeMisreadings(perfect, StrokeClass::Na), "");
}
