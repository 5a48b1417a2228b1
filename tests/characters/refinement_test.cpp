// SPDX-License-Identifier: Apache-2.0
// The per-character refinement: differential evolution bends each placed stroke towards the
// glyph's own stroke, never makes it worse, repeats itself from the same seed and refuses
// settings outside their sense.

#include <gtest/gtest.h>

#include <stdexcept>

#include "characters/character_evaluation.h"
#include "characters/em_square.h"
#include "characters/ink_metrics.h"
#include "characters/stroke_refinement.h"
#include "median_models.h"
#include "strokes/dataset_file.h"
#include "support/test_files.h"

namespace calligraphy {
namespace {

struct Composed {
    const CharacterRecord* record;
    ComposedCharacter character;
};

Composed composedYong(const WritingSetup& setup) {
    const StrokeDataset& dataset = defaultDataset();
    const std::uint32_t yong = *dataset.findCharacter("永");
    return {&dataset.characters()[yong],
            composeCharacter(dataset, yong, testing::medianModels(dataset), setup,
                             testing::rigidComposition())};
}

double strokeIou(const WritingSetup& setup, const StrokeTrajectory& trajectory,
                 const StrokeRecord& stroke, int pixels) {
    return compareInk(placedStrokeInk(setup, trajectory, pixels),
                      strokeOutlineImage(stroke, pixels))
        .iou;
}

TEST(StrokeRefinement, BringsADisplacedStrokeBackOntoItsOutline) {
    const WritingSetup setup = characterWritingSetup();
    Composed yong = composedYong(setup);
    PlacedTrajectory& placed = yong.character.strokes[1].placed;  // the 横折钩's bar and fold
    const StrokeRecord& outline = yong.record->strokes[1];
    const double aligned = strokeIou(setup, placed.trajectory, outline, 128);
    for (TrajectoryPoint& p : placed.trajectory.points) {
        p.x += 40.0 / kEmUnits;  // 40 font units to the right: most of a stroke's width
    }
    const double displaced = strokeIou(setup, placed.trajectory, outline, 128);
    ASSERT_LT(displaced, aligned - 0.2) << "the shift must matter for the test to mean anything";

    RefinementSettings settings;
    settings.enabled = true;
    const StrokeRefinement result = refinePlacedStroke(
        placed, strokeOutlineImage(outline, settings.pixels), setup, settings, 7);
    EXPECT_NEAR(result.iouBefore, displaced, 1e-12);
    EXPECT_GT(result.iouAfter, displaced + 0.2);
    EXPECT_GE(result.iouAfter, aligned - 0.05);
    EXPECT_NEAR(strokeIou(setup, placed.trajectory, outline, 128), result.iouAfter, 1e-12);
    EXPECT_GT(result.evaluations, settings.population * settings.generations);
    // Still a stroke written in the same direction: it starts where it started.
    EXPECT_LT(placed.trajectory.points.front().x, placed.trajectory.points.back().x);
}

// The glyph's median is where DE starts besides the placement: with no generation at all, a
// displaced stroke given its glyph stroke is already back on the outline; without, only DE's
// first random members near the placement are tried.
TEST(StrokeRefinement, StartsFromThePlacementTracedAlongTheGlyphsMedian) {
    const WritingSetup setup = characterWritingSetup();
    Composed yong = composedYong(setup);
    const StrokeRecord& glyph = yong.record->strokes[1];
    PlacedTrajectory displaced = yong.character.strokes[1].placed;
    for (TrajectoryPoint& p : displaced.trajectory.points) {
        p.x += 40.0 / kEmUnits;
    }
    RefinementSettings settings;
    settings.enabled = true;
    settings.generations = 0;
    const GrayImage outline = strokeOutlineImage(glyph, settings.pixels);
    PlacedTrajectory alone = displaced, traced = displaced;
    const StrokeRefinement without = refinePlacedStroke(alone, outline, setup, settings, 7);
    const StrokeRefinement with = refinePlacedStroke(traced, outline, setup, settings, 7, &glyph);
    EXPECT_DOUBLE_EQ(with.iouBefore, without.iouBefore);
    EXPECT_GT(with.iouAfter, with.iouBefore + 0.2);
    EXPECT_GT(with.iouAfter, without.iouAfter + 0.1);  // more than DE's random first members
    // Traced in its own order: it still starts at the glyph stroke's start.
    const PlanePoint start = characterFrameOf({glyph.median.front().x, glyph.median.front().y});
    EXPECT_NEAR(traced.trajectory.points.front().x, start.x, 1e-9);
    EXPECT_NEAR(traced.trajectory.points.front().y, start.y, 1e-9);
}

TEST(StrokeRefinement, EveryStrokeOfACharacterIsAtLeastAsGoodAndTheCharacterBetter) {
    const WritingSetup setup = characterWritingSetup();
    Composed yong = composedYong(setup);
    RefinementSettings settings;
    settings.enabled = true;
    settings.generations = 15;
    const std::vector<StrokeRefinement> results =
        refineCharacter(*yong.record, yong.character, setup, settings);
    ASSERT_EQ(results.size(), yong.record->strokes.size());
    // Every stroke the placement wrote as its stroke is still written as it, refined.
    const Composed placed = composedYong(setup);
    for (std::size_t s = 0; s < results.size(); ++s) {
        if (placedQuizProblem(placed.character.strokes[s].placed.trajectory, *yong.record, s) ==
            "none") {
            EXPECT_EQ(
                placedQuizProblem(yong.character.strokes[s].placed.trajectory, *yong.record, s),
                "none")
                << s;
        }
    }
    double before = 0, after = 0;
    for (const StrokeRefinement& r : results) {
        EXPECT_GE(r.iouAfter, r.iouBefore);
        before += r.iouBefore;
        after += r.iouAfter;
    }
    EXPECT_GT(after, before + 0.02 * static_cast<double>(results.size()));

    const StrokeDataset& dataset = defaultDataset();
    const std::uint32_t index = *dataset.findCharacter("永");
    const CharacterModels models = testing::medianModels(dataset);
    const EvaluatedCharacter plain =
        evaluateCharacter(dataset, index, models, setup, testing::rigidComposition(), 128);
    const EvaluatedCharacter refined = evaluateCharacter(
        dataset, index, models, setup, testing::rigidComposition(), 128, settings);
    EXPECT_TRUE(plain.refinement.empty());
    EXPECT_EQ(refined.refinement.size(), results.size());
    EXPECT_GT(refined.measure.written.iou, plain.measure.written.iou + 0.02);
}

TEST(StrokeRefinement, TheSameSeedRefinesTheSameWay) {
    const WritingSetup setup = characterWritingSetup();
    RefinementSettings settings;
    settings.enabled = true;
    settings.generations = 5;
    settings.points = 9;
    Composed first = composedYong(setup), second = composedYong(setup);
    refineCharacter(*first.record, first.character, setup, settings);
    refineCharacter(*second.record, second.character, setup, settings);
    for (std::size_t s = 0; s < first.character.strokes.size(); ++s) {
        const auto& a = first.character.strokes[s].placed.trajectory.points;
        const auto& b = second.character.strokes[s].placed.trajectory.points;
        // Refined (resampled to 9 points), or the placement kept where the refinement stopped
        // being the stroke.
        ASSERT_TRUE(a.size() == 9u || a.size() == 6u) << a.size();
        ASSERT_EQ(a.size(), b.size());
        for (std::size_t t = 0; t < a.size(); ++t) {
            EXPECT_EQ(a[t].x, b[t].x);
            EXPECT_EQ(a[t].y, b[t].y);
            EXPECT_EQ(a[t].pressure, b[t].pressure);
        }
    }
}

TEST(StrokeRefinement, SettingsOutsideTheirSenseAreRefusedByName) {
    const auto message = [](auto change) {
        RefinementSettings settings;
        change(settings);
        return testing::errorMessage<std::invalid_argument>(
            [&] { checkRefinementSettings(settings); });
    };
    EXPECT_NE(message([](RefinementSettings& s) { s.reachUnits = 0; }).find("reach"),
              std::string::npos);
    EXPECT_NE(message([](RefinementSettings& s) { s.pressureLow = 1.2; }).find("pressure"),
              std::string::npos);
    EXPECT_NE(message([](RefinementSettings& s) { s.population = 3; }).find("population"),
              std::string::npos);
    EXPECT_NE(message([](RefinementSettings& s) { s.generations = -1; }).find("generations"),
              std::string::npos);
    EXPECT_NE(message([](RefinementSettings& s) { s.pixels = 8; }).find("(got 8)"),
              std::string::npos);
    EXPECT_NO_THROW(checkRefinementSettings(RefinementSettings{}));
}

}  // namespace
}  // namespace calligraphy
