// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <atomic>

#include "core/errors.h"
#include "evaluation/evaluator_training.h"
#include "strokes/dataset_file.h"
#include "strokes/training_sets.h"

using namespace calligraphy;

namespace {

std::vector<GrayImage> realStrokes(StrokeClass stroke, std::size_t count) {
    const StrokeDataset& dataset = defaultDataset();
    ClassSelection selection = selectClassSamples(dataset, stroke);
    selection.train.resize(count);
    return renderSamples(dataset, selection.train);
}

}  // namespace

TEST(EvaluatorTraining, AShortTrainingOnRealStrokesLowersTheValidationLoss) {
    const std::vector<GrayImage> images = realStrokes(StrokeClass::Heng, 200);
    StrokeEvaluator evaluator(StrokeClass::Heng);
    TrainingOptions options;
    options.maxEpochs = 4;
    options.seed = 3;
    options.validationFraction = 0.2;
    std::vector<EpochRecord> seen;
    int batches = 0;
    trainEvaluator(evaluator, images, options,
                   {[&](int, int, int) { ++batches; },
                    [&](const EpochRecord& epoch) {
                        seen.push_back(epoch);
                        return true;
                    }});
    const TrainingRecord& record = evaluator.training();
    ASSERT_EQ(record.history.size(), 4u);
    EXPECT_EQ(seen.size(), 4u);
    EXPECT_EQ(batches, 4 * 3);  // 160 training images in batches of 64
    EXPECT_EQ(record.trainImages, 160u);
    EXPECT_EQ(record.validationImages, 40u);
    EXPECT_LT(record.history.back().validationLoss, 0.7 * record.history.front().validationLoss);
    EXPECT_LT(record.history.back().trainLoss, record.history.front().trainLoss);
}

TEST(EvaluatorTraining, IsDeterministicForASeed) {
    const std::vector<GrayImage> images = realStrokes(StrokeClass::Na, 40);
    TrainingOptions options;
    options.maxEpochs = 2;
    options.batchSize = 16;
    StrokeEvaluator a(StrokeClass::Na), b(StrokeClass::Na);
    trainEvaluator(a, images, options);
    trainEvaluator(b, images, options);
    EXPECT_EQ(a.training().history.back().validationLoss,
              b.training().history.back().validationLoss);
    EXPECT_EQ(a.score(images), b.score(images));
}

TEST(EvaluatorTraining, CancellingKeepsTheBestCompleteEpoch) {
    const std::vector<GrayImage> images = realStrokes(StrokeClass::Na, 40);
    TrainingOptions options;
    options.maxEpochs = 10;
    options.batchSize = 16;
    StrokeEvaluator evaluator(StrokeClass::Na);
    std::atomic<bool> stop{false};
    trainEvaluator(evaluator, images, options,
                   {nullptr,
                    [&](const EpochRecord& epoch) {
                        if (epoch.epoch == 2) {
                            stop = true;
                        }
                        return true;
                    },
                    &stop});
    EXPECT_TRUE(evaluator.training().cancelled);
    EXPECT_EQ(evaluator.training().epochsRun, 2);
}

TEST(EvaluatorTraining, PreconditionsNameTheValue) {
    StrokeEvaluator evaluator(StrokeClass::Na);
    TrainingOptions options;
    EXPECT_THROW(trainEvaluator(evaluator, std::vector<GrayImage>(5, GrayImage(28, 28)), options),
                 InputError);
    options.validationFraction = 0.9;
    try {
        trainEvaluator(evaluator, std::vector<GrayImage>(20, GrayImage(28, 28)), options);
        FAIL();
    } catch (const InputError& error) {
        EXPECT_NE(std::string(error.what()).find("validation fraction"), std::string::npos);
    }
}
