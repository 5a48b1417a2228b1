// SPDX-License-Identifier: Apache-2.0
// Whose model writes a stroke: a type the run has learnt writes its own strokes; one
// it has not is written by its stand-in class, and only then is just the part of the stand-in's
// path that fits the stroke placed.

#include <gtest/gtest.h>

#include "characters/character_composition.h"
#include "characters/character_writer.h"
#include "characters/median_models.h"
#include "strokes/dataset_file.h"

namespace calligraphy {
namespace {

TEST(TypeModels, ALearntTypeWritesItsOwnStrokesAndTheOthersTheirStandIn) {
    const StrokeDataset& dataset = defaultDataset();
    const std::uint32_t shi = *dataset.findCharacter("十");
    CharacterModels models = testing::medianModels(dataset);
    EXPECT_EQ(models.writerOf(StrokeClass::Shu), StrokeClass::Heng);
    EXPECT_EQ(models.writerOf(StrokeClass::Heng), StrokeClass::Heng);
    const ComposedCharacter before =
        composeCharacter(dataset, shi, models, characterWritingSetup());
    ASSERT_EQ(before.strokes.size(), 2u);
    EXPECT_EQ(before.strokes[1].type, static_cast<std::size_t>(StrokeClass::Shu));
    EXPECT_EQ(before.strokes[1].writtenBy, StrokeClass::Heng);

    // 竖 learnt: a vertical model of its own (a real training 竖 along its median).
    LearnedModel shu = *models.byType[static_cast<std::size_t>(StrokeClass::Heng)];
    shu.stroke = StrokeClass::Shu;
    shu.model.mean =
        trajectoryAlongMedian(
            dataset.stroke(dataset.strokesOf(StrokeClass::Shu, Split::Train).front()).median, 6,
            2.0)
            .points;
    models.byType[static_cast<std::size_t>(StrokeClass::Shu)] = shu;
    EXPECT_EQ(models.writerOf(StrokeClass::Shu), StrokeClass::Shu);
    const ComposedCharacter after = composeCharacter(dataset, shi, models, characterWritingSetup());
    EXPECT_EQ(after.strokes[1].writtenBy, StrokeClass::Shu);
    EXPECT_EQ(after.strokes[0].writtenBy, StrokeClass::Heng);
    // Its own model is placed whole (only a stand-in may be cut to the part the stroke has),
    // along the median.
    EXPECT_EQ(after.strokes[1].placed.prefix, 1.0);
    EXPECT_LT(after.strokes[1].placed.fitResidual, 0.3);
}

}  // namespace
}  // namespace calligraphy
