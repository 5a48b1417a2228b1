// SPDX-License-Identifier: Apache-2.0
// The style variants' machinery (learning/stroke_style.h, learning/style_archive.h): a style in
// units of the class's real range, the MAP-Elites archive that keeps the best model of each
// style, and the choice of variants that are both good and different.

#include <gtest/gtest.h>

#include <cmath>

#include "learning/stroke_fitness.h"
#include "learning/stroke_style.h"
#include "learning/style_archive.h"

using namespace calligraphy;

namespace {

constexpr double kPi = 3.14159265358979323846;

// Real strokes 40–70 mm long, 3–6 mm wide, slanting within ±0.2 rad of 0.1 rad.
StyleSpread spread() {
    StyleSpread s;
    s.lengthLowMm = 40;
    s.lengthHighMm = 70;
    s.widthLowMm = 3;
    s.widthHighMm = 6;
    s.slantCentre = 0.1;
    s.slantLow = -0.2;
    s.slantHigh = 0.2;
    return s;
}

PathShape line(double heading) {
    PathShape shape;
    for (int i = 0; i < kShapePoints; ++i) {
        shape.x.push_back(std::cos(heading) * i);
        shape.y.push_back(std::sin(heading) * i);
    }
    return shape;
}

}  // namespace

TEST(StrokeStyle, IsMeasuredInUnitsOfTheRealRange) {
    const auto low = styleCoordinates({40, 3, 0.1 - 0.2}, spread());
    const auto high = styleCoordinates({70, 6, 0.1 + 0.2}, spread());
    for (int d = 0; d < 3; ++d) {
        EXPECT_NEAR(low[static_cast<std::size_t>(d)], 0.0, 1e-12) << d;
        EXPECT_NEAR(high[static_cast<std::size_t>(d)], 1.0, 1e-12) << d;
    }
    // Slant wraps: a heading a full turn away is the same slant.
    EXPECT_NEAR(styleDistance({50, 4, 0.1}, {50, 4, 0.1 + 2 * kPi}, spread()), 0.0, 1e-9);
    EXPECT_NEAR(styleDistance({40, 4, 0.1}, {70, 4, 0.1}, spread()), 1.0, 1e-12);

    // A dimension in which real strokes barely differ is widened to its floor (2 mm), so that
    // noise there does not pass for style.
    StyleSpread narrow = spread();
    narrow.lengthHighMm = narrow.lengthLowMm + 0.1;
    EXPECT_NEAR(styleDistance({40, 4, 0.1}, {41, 4, 0.1}, narrow), 0.5, 1e-12);
}

TEST(StrokeStyle, SamplesAndRealMediansGiveIt) {
    SampleMeasure a, b, blank;
    a.score = b.score = 0.5;
    a.inkWidthMm = 50;
    a.inkHeightMm = 10;
    a.strokeWidthMm = 4;
    a.slant = 0.2;
    b.inkWidthMm = 10;
    b.inkHeightMm = 60;
    b.strokeWidthMm = 6;
    b.slant = 0.4;
    const StrokeStyle style = styleOfSamples({a, b, blank});  // the blank one is left out
    EXPECT_DOUBLE_EQ(style.lengthMm, 55);
    EXPECT_DOUBLE_EQ(style.widthMm, 5);
    EXPECT_NEAR(style.slant, 0.3, 1e-12);
    EXPECT_NEAR(chordHeading(line(-1.2)), -1.2, 1e-12);

    StrokePriors priors;
    priors.lengthLowMm = 40;
    priors.lengthHighMm = 70;
    for (int i = 0; i <= 10; ++i) {
        priors.medians.push_back(line(-1.0 + 0.02 * i));  // −1.0 … −0.8 rad
    }
    const StyleSpread real = styleSpread(priors);
    EXPECT_NEAR(real.slantCentre, -0.9, 1e-9);
    EXPECT_NEAR(real.slantLow, -0.08, 1e-9);  // 10 % quantile about the centre
    EXPECT_NEAR(real.slantHigh, 0.08, 1e-9);
    EXPECT_DOUBLE_EQ(real.lengthHighMm, 70);
}

TEST(StyleArchive, KeepsTheBestModelOfEachStyleInCellOrder) {
    StyleArchive archive(spread());
    const StrokeStyle shortLight{42, 3.2, 0.1}, longHeavy{68, 5.8, 0.1};
    EXPECT_NE(archive.cellOf(shortLight), archive.cellOf(longHeavy));
    // Beyond the real range: the edge cells, never outside the grid.
    EXPECT_EQ(archive.cellOf({500, 50, 3}), kStyleCells - 1);
    EXPECT_EQ(archive.cellOf({0, 0, -3}), 0);
    EXPECT_EQ(archive.cellOf({std::nan(""), 4, 0.1}), archive.cellOf({0, 4, 0.1}));

    archive.offer({1}, 0.5, longHeavy);
    archive.offer({2}, 0.3, shortLight);
    archive.offer({3}, 0.4, longHeavy);              // worse in its cell: not kept
    archive.offer({4}, 0.5, longHeavy);              // a tie keeps the earlier model
    archive.offer({5}, 0.6, shortLight);             // better: replaces
    archive.offer({6}, std::nan(""), {55, 4, 0.1});  // no fitness, no elite
    ASSERT_EQ(archive.elites().size(), 2u);
    EXPECT_LT(archive.elites()[0].cell, archive.elites()[1].cell);
    const StyleElite& a = archive.elites()[0];
    const StyleElite& b = archive.elites()[1];
    EXPECT_EQ((a.cell == archive.cellOf(shortLight) ? a : b).model, std::vector<double>{5});
    EXPECT_EQ((a.cell == archive.cellOf(longHeavy) ? a : b).model, std::vector<double>{1});
}

TEST(StyleArchive, VariantsAreGoodAndDifferentFromTheModelAndEachOther) {
    const StrokeStyle model{55, 4.5, 0.1};
    const std::vector<StyleElite> candidates = {
        {0, 0.95, {56, 4.6, 0.1}, {0}},   // good but the model's own style
        {1, 0.70, {40, 3.0, 0.1}, {1}},   // far, but below 85 % of the model's fitness
        {2, 0.90, {69, 4.5, 0.1}, {2}},   // farthest and good: first
        {3, 0.88, {42, 4.5, 0.1}, {3}},   // far from both: second
        {4, 0.89, {67, 4.6, 0.12}, {4}},  // good, but next to the first variant
    };
    const std::vector<std::size_t> chosen = pickStyleVariants(candidates, model, 1.0, spread());
    ASSERT_EQ(chosen.size(), 2u);
    EXPECT_EQ(chosen[0], 2u);
    EXPECT_EQ(chosen[1], 3u);
    EXPECT_TRUE(pickStyleVariants({candidates[0], candidates[1]}, model, 1.0, spread()).empty());
    EXPECT_TRUE(pickStyleVariants({}, model, 1.0, spread()).empty());
}
