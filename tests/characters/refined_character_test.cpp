// SPDX-License-Identifier: Apache-2.0
// A character refined in another process (calligraphy-mpi's ranks): the refinement as bytes,
// put back into the composition, writes exactly the ink of a character refined in place; the
// decoder refuses what its encoder did not make.

#include <gtest/gtest.h>

#include "characters/character_evaluation.h"
#include "characters/em_square.h"
#include "characters/refined_character.h"
#include "core/errors.h"
#include "median_models.h"
#include "strokes/dataset_file.h"

namespace calligraphy {
namespace {

struct Fixture {
    const StrokeDataset& dataset = defaultDataset();
    CharacterModels models = testing::medianModels(dataset);
    WritingSetup setup = characterWritingSetup();
    RefinementSettings refinement = [] {
        RefinementSettings settings;
        settings.enabled = true;
        settings.generations = 12;  // enough to move the strokes, quick enough for a unit test
        return settings;
    }();

    std::uint32_t character(const char* utf8) const { return *dataset.findCharacter(utf8); }
    EvaluatedCharacter evaluate(std::uint32_t c, const RefinedCharacter* elsewhere) const {
        return evaluateCharacter(dataset, c, models, setup, testing::rigidComposition(), 128,
                                 refinement, WriterKind::Kinematic, elsewhere);
    }
};

TEST(RefinedCharacter, RefinedElsewhereAndCarriedAsBytesItWritesTheSameInkAsRefinedInPlace) {
    const Fixture fixture;
    RefinedCharacters refined;
    for (const char* c : {"永", "九"}) {
        const std::uint32_t index = fixture.character(c);
        refined[index] =
            refineComposedCharacter(fixture.dataset, index, fixture.models, fixture.setup,
                                    testing::rigidComposition(), fixture.refinement);
    }
    const RefinedCharacters carried =
        decodeRefinedCharacters(encodeRefinedCharacters(refined), "test");
    ASSERT_EQ(carried.size(), 2u);
    for (const auto& [index, character] : carried) {
        const EvaluatedCharacter inPlace = fixture.evaluate(index, nullptr);
        const EvaluatedCharacter elsewhere = fixture.evaluate(index, &character);
        ASSERT_EQ(inPlace.refinement.size(), elsewhere.refinement.size());
        bool moved = false;
        for (std::size_t s = 0; s < inPlace.refinement.size(); ++s) {
            EXPECT_EQ(inPlace.refinement[s].iouAfter, elsewhere.refinement[s].iouAfter);
            EXPECT_EQ(inPlace.refinement[s].evaluations, elsewhere.refinement[s].evaluations);
            moved = moved || inPlace.refinement[s].iouAfter > inPlace.refinement[s].iouBefore;
        }
        EXPECT_TRUE(moved) << "the refinement must change the character for the test to mean "
                              "anything";
        EXPECT_EQ(inPlace.written.ink.pixels, elsewhere.written.ink.pixels);
        EXPECT_EQ(inPlace.measure.written.iou, elsewhere.measure.written.iou);
        // And not the ink of the placement alone.
        RefinementSettings off = fixture.refinement;
        off.enabled = false;
        const EvaluatedCharacter placed =
            evaluateCharacter(fixture.dataset, index, fixture.models, fixture.setup,
                              testing::rigidComposition(), 128, off);
        EXPECT_NE(placed.written.ink.pixels, elsewhere.written.ink.pixels);
    }
}

TEST(RefinedCharacter, ARefinementOfAnotherStrokeCountIsRefused) {
    const Fixture fixture;
    const RefinedCharacter yong =
        refineComposedCharacter(fixture.dataset, fixture.character("永"), fixture.models,
                                fixture.setup, testing::rigidComposition(), fixture.refinement);
    EXPECT_THROW(fixture.evaluate(fixture.character("九"), &yong), InputError);
}

TEST(RefinedCharacter, TheDecoderRefusesEveryTruncationAndForeignBytes) {
    const Fixture fixture;
    RefinedCharacters refined;
    const std::uint32_t jiu = fixture.character("九");
    refined[jiu] = refineComposedCharacter(fixture.dataset, jiu, fixture.models, fixture.setup,
                                           testing::rigidComposition(), fixture.refinement);
    const std::string bytes = encodeRefinedCharacters(refined);
    for (std::size_t size = 0; size < bytes.size(); ++size) {
        EXPECT_THROW(decodeRefinedCharacters(bytes.substr(0, size), "cut"), InputError) << size;
    }
    EXPECT_THROW(decodeRefinedCharacters(bytes + "x", "longer"), InputError);
    std::string foreign = bytes;
    foreign[0] = 'X';
    EXPECT_THROW(decodeRefinedCharacters(foreign, "foreign"), InputError);
    EXPECT_TRUE(decodeRefinedCharacters(encodeRefinedCharacters({}), "none").empty());
}

}  // namespace
}  // namespace calligraphy
