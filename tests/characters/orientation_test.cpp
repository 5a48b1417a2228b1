// SPDX-License-Identifier: Apache-2.0
// Orientation end to end: 永 and 乙, whose strokes have no mirror symmetry, composed, written by
// the arm and imaged in the em square, must lie on their glyph — not on its mirror image, not
// upside down — in the written image and in the side-by-side picture.

#include <gtest/gtest.h>

#include "characters/character_evaluation.h"
#include "characters/character_sheet.h"
#include "characters/em_square.h"
#include "characters/median_models.h"
#include "strokes/dataset_file.h"

namespace calligraphy {
namespace {

GrayImage mirrored(const GrayImage& image) {
    GrayImage result(image.width, image.height);
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            result.at(x, y) = image.at(image.width - 1 - x, y);
        }
    }
    return result;
}

GrayImage upsideDown(const GrayImage& image) {
    GrayImage result(image.width, image.height);
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            result.at(x, y) = image.at(x, image.height - 1 - y);
        }
    }
    return result;
}

class Orientation : public ::testing::TestWithParam<const char*> {};

TEST_P(Orientation, WrittenCharacterLiesOnItsGlyph) {
    const StrokeDataset& dataset = defaultDataset();
    const auto index = dataset.findCharacter(GetParam());
    ASSERT_TRUE(index.has_value());
    const CharacterModels models = testing::medianModels(dataset, GetParam());
    const WritingSetup setup = characterWritingSetup();
    const EvaluatedCharacter result =
        evaluateCharacter(dataset, *index, models, setup, CompositionSettings{}, 128);
    const GrayImage& ink = result.written.ink;
    const double iou = result.measure.written.iou;
    EXPECT_GT(iou, 0.4) << GetParam();
    EXPECT_GT(iou, compareInk(mirrored(ink), result.glyph).iou + 0.15) << GetParam();
    EXPECT_GT(iou, compareInk(upsideDown(ink), result.glyph).iou + 0.15) << GetParam();

    // The side-by-side picture: the written character on the left, unflipped — its dark pixels
    // are where the ink is.
    const ColorImage picture = characterBesideGlyph(ink, result.glyph);
    const int left = 8;  // the sheet's margin
    int agree = 0, inked = 0;
    for (int y = 0; y < ink.height; ++y) {
        for (int x = 0; x < ink.width; ++x) {
            if (ink.at(x, y) > 0.9f) {
                ++inked;
                agree += picture.at(left + x, left + y, 1) < 80 ? 1 : 0;
            }
        }
    }
    EXPECT_GT(agree, inked * 9 / 10);
}

INSTANTIATE_TEST_SUITE_P(AsymmetricCharacters, Orientation, ::testing::Values("永", "乙"));

TEST(Orientation, TheGlyphIsTheRightWayUp) {
    const StrokeDataset& dataset = defaultDataset();
    const auto yong = dataset.findCharacter("永");
    ASSERT_TRUE(yong.has_value());
    // The glyph itself is the font's way up: its first stroke (永's dot) is in the top quarter of
    // the image, as on the page.
    const GrayImage first = strokeOutlineImage(dataset.characters()[*yong].strokes[0], 128);
    double rowSum = 0, weight = 0;
    for (int y = 0; y < first.height; ++y) {
        for (int x = 0; x < first.width; ++x) {
            rowSum += y * first.at(x, y);
            weight += first.at(x, y);
        }
    }
    EXPECT_LT(rowSum / weight, 32) << "永";
}

TEST(Orientation, StrokesAreWrittenInTheDatasOrderAndDirection) {
    const StrokeDataset& dataset = defaultDataset();
    const auto index = dataset.findCharacter("永");
    const CharacterModels models = testing::medianModels(dataset);
    const ComposedCharacter composed =
        composeCharacter(dataset, *index, models, characterWritingSetup());
    const CharacterRecord& record = dataset.characters()[*index];
    ASSERT_EQ(composed.strokes.size(), record.strokes.size());
    for (std::size_t s = 0; s < record.strokes.size(); ++s) {
        const auto& points = composed.strokes[s].placed.trajectory.points;
        const PlanePoint start = characterFrameOf(
            {record.strokes[s].median.front().x, record.strokes[s].median.front().y});
        const PlanePoint end = characterFrameOf(
            {record.strokes[s].median.back().x, record.strokes[s].median.back().y});
        const auto distance = [](const TrajectoryPoint& p, const PlanePoint& q) {
            return std::hypot(p.x - q.x, p.y - q.y);
        };
        EXPECT_LT(distance(points.front(), start), distance(points.front(), end)) << s;
        EXPECT_LT(distance(points.back(), end), distance(points.back(), start)) << s;
    }
}

}  // namespace
}  // namespace calligraphy
