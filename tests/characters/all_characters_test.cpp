// SPDX-License-Identifier: Apache-2.0
// Every character of the dataset can be composed: each stroke has a type, its model is placed
// on it, and every placed trajectory is one the writers accept (placement only, no writing).

#include <gtest/gtest.h>

#include "characters/character_composition.h"
#include "characters/character_writer.h"
#include "characters/median_models.h"
#include "core/parallel.h"
#include "strokes/dataset_file.h"

namespace calligraphy {
namespace {

TEST(AllCharacters, EveryCharacterComposes) {
    const StrokeDataset& dataset = defaultDataset();
    const CharacterModels models = testing::medianModels(dataset);
    const WritingSetup setup = characterWritingSetup();
    const std::size_t count = dataset.characters().size();
    std::vector<std::string> failures(count);
    for (const CompositionStyle style : {CompositionStyle::Neat, CompositionStyle::Varied}) {
        parallelFor(count, [&](std::size_t c) {
            try {
                CompositionSettings settings;
                settings.style = style;
                const ComposedCharacter composed = composeCharacter(
                    dataset, static_cast<std::uint32_t>(c), models, setup, settings);
                if (composed.strokes.size() != dataset.characters()[c].strokes.size()) {
                    failures[c] = "stroke count";
                }
                for (const ComposedStroke& stroke : composed.strokes) {
                    validateTrajectory(stroke.placed.trajectory);
                }
            } catch (const std::exception& error) {
                failures[c] = error.what();
            }
        });
        std::size_t failed = 0;
        for (std::size_t c = 0; c < count; ++c) {
            if (!failures[c].empty() && failed++ < 5) {
                ADD_FAILURE() << dataset.characters()[c].utf8() << ": " << failures[c];
            }
        }
        EXPECT_EQ(failed, 0u) << "of " << count << " (" << compositionStyleName(style) << ")";
    }
    EXPECT_EQ(count, 6807u);  // every usable character, 心 and 出 among them
}

}  // namespace
}  // namespace calligraphy
