// SPDX-License-Identifier: Apache-2.0
// The simulated arm writes a whole character: in Bullet, through the whole movement, its ink
// where its tip went — close to the plan (the arm tracks it within a millimetre or so) but its
// own, and the same every time.

#include <gtest/gtest.h>

#include "characters/character_evaluation.h"
#include "median_models.h"
#include "strokes/dataset_file.h"

namespace calligraphy {
namespace {

TEST(SimulatedCharacterWriting, FollowsThePlanCloselyAndRepeatsItself) {
    const StrokeDataset& dataset = defaultDataset();
    const CharacterModels models = testing::medianModels(dataset);
    const WritingSetup setup = characterWritingSetup();
    const std::uint32_t shi = *dataset.findCharacter("十");
    const EvaluatedCharacter kinematic =
        evaluateCharacter(dataset, shi, models, setup, CompositionSettings{}, 128);
    const EvaluatedCharacter simulated = evaluateCharacter(
        dataset, shi, models, setup, CompositionSettings{}, 128, {}, WriterKind::Simulated);
    ASSERT_TRUE(simulated.written.tracking.has_value());
    EXPECT_FALSE(kinematic.written.tracking.has_value());
    EXPECT_LT(simulated.written.tracking->rms, 2.0);  // mm
    EXPECT_GT(simulated.measure.written.iou, 0.3);
    EXPECT_NEAR(simulated.measure.written.iou, kinematic.measure.written.iou, 0.15);
    EXPECT_NE(simulated.written.ink.pixels, kinematic.written.ink.pixels);  // really simulated
    const EvaluatedCharacter again = evaluateCharacter(
        dataset, shi, models, setup, CompositionSettings{}, 128, {}, WriterKind::Simulated);
    EXPECT_EQ(again.written.ink.pixels, simulated.written.ink.pixels);
    std::printf("十: IoU kinematic %.3f, simulated %.3f (tracking rms %.2f mm, max %.2f mm)\n",
                kinematic.measure.written.iou, simulated.measure.written.iou,
                simulated.written.tracking->rms, simulated.written.tracking->max);
}

}  // namespace
}  // namespace calligraphy
