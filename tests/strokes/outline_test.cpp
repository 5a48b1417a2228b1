// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include "core/errors.h"
#include "strokes/outline.h"

using namespace calligraphy;

TEST(Outline, ParsesHanziWriterPaths) {
    const OutlinePath path = parseSvgPath("M 440 788 Q 497 731 535 718 L 532 448 C 1 2 3 4 5 6 Z");
    ASSERT_EQ(path.verbs.size(), 5u);
    EXPECT_EQ(path.verbs[0], PathVerb::MoveTo);
    EXPECT_EQ(path.verbs[1], PathVerb::QuadTo);
    EXPECT_EQ(path.verbs[2], PathVerb::LineTo);
    EXPECT_EQ(path.verbs[3], PathVerb::CubicTo);
    EXPECT_EQ(path.verbs[4], PathVerb::Close);
    ASSERT_EQ(path.points.size(), 1u + 2u + 1u + 3u);
    EXPECT_FLOAT_EQ(path.points[0].x, 440);
    EXPECT_FLOAT_EQ(path.points[0].y, 788);
    EXPECT_FLOAT_EQ(path.points[6].y, 6);
}

TEST(Outline, RejectsWhatItCannotRead) {
    EXPECT_THROW(parseSvgPath("M 1 2 A 3 4"), InputError);  // arcs are not used
    EXPECT_THROW(parseSvgPath("L 1 2"), InputError);        // must start with a move
    EXPECT_THROW(parseSvgPath("M 1"), InputError);          // missing coordinate
    EXPECT_THROW(parseSvgPath("M 1 x"), InputError);        // not a number
    EXPECT_THROW(parseSvgPath("M 1 nan"), InputError);      // not finite
    try {
        parseSvgPath("M 1 2 S 3 4");
        FAIL();
    } catch (const InputError& error) {
        EXPECT_NE(std::string(error.what()).find("'S'"), std::string::npos) << error.what();
    }
}

TEST(Outline, FlattenedQuadraticStaysOnTheCurve) {
    // The quadratic from (0,0) via (50,100) to (100,0) peaks at (50,50).
    const auto polygons = flattenOutline(parseSvgPath("M 0 0 Q 50 100 100 0 Z"), 0.25f);
    ASSERT_EQ(polygons.size(), 1u);
    const Polyline& line = polygons[0];
    EXPECT_GT(line.size(), 8u);
    const Bounds bounds = boundsOf(line);
    EXPECT_NEAR(bounds.maxY, 50, 0.5);
    EXPECT_FLOAT_EQ(line.back().x, 100);
    // Length of the parabola y = x(100-x)/50 over [0, 100] is about 147.9.
    EXPECT_NEAR(polylineLength(line), 147.9, 0.5);
}

TEST(Outline, ACurveWithCollinearControlPointsIsOneStraightSegment) {
    // In float, |c p0| + |p0 p1| - |c p1| is -9.5e-7 here, not 0: its square root was NaN and
    // the segment count undefined behaviour (fuzz_dataset_file, tests/fuzz/regressions/).
    const auto polygons = flattenOutline(parseSvgPath("M 0 0 Q 2.25 4.5 6.75 13.5 Z"));
    ASSERT_EQ(polygons.size(), 1u);
    ASSERT_EQ(polygons[0].size(), 2u);
    EXPECT_FLOAT_EQ(polygons[0].back().x, 6.75f);
    EXPECT_FLOAT_EQ(polygons[0].back().y, 13.5f);
}
