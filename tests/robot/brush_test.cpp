// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "robot/brush.h"
#include "robot/stroke_writer.h"

using namespace calligraphy;

namespace {

constexpr double kPixelsPerMm = 8;

// A 60 × 30 mm canvas, y up, origin at its lower-left corner.
GrayImage blankCanvas() {
    return GrayImage(static_cast<int>(60 * kPixelsPerMm), static_cast<int>(30 * kPixelsPerMm));
}

CanvasFrame canvasFrame() {
    return CanvasFrame{0, 30, kPixelsPerMm};
}

std::vector<BrushSample> horizontalLine(double depth, int count = 200) {
    std::vector<BrushSample> samples;
    for (int i = 0; i < count; ++i) {
        samples.push_back({10 + 40.0 * i / (count - 1), 15, depth});
    }
    return samples;
}

// Ink width (mm) of column x: summed coverage, so anti-aliased edges count by their share.
double columnWidth(const GrayImage& image, int x) {
    double sum = 0;
    for (int y = 0; y < image.height; ++y) {
        sum += image.at(x, y);
    }
    return sum / kPixelsPerMm;
}

double inkSum(const GrayImage& image) {
    double sum = 0;
    for (float value : image.pixels) {
        sum += value;
    }
    return sum;
}

}  // namespace

TEST(Brush, FootprintWidensMonotonicallyWithDepthAndVanishesAtZero) {
    const BrushModel brush;
    EXPECT_EQ(footprintRadius(brush, 0), 0);
    EXPECT_EQ(footprintRadius(brush, -1), 0);
    double previous = 0;
    for (double depth = 0.05; depth <= 5; depth += 0.05) {
        const double radius = footprintRadius(brush, depth);
        EXPECT_GT(radius, previous) << depth;
        previous = radius;
    }
    // Stamped: more pressure, more ink, everywhere along the line.
    double previousInk = 0;
    for (double depth : {0.5, 1.0, 2.0, 3.0, 4.0, 5.0}) {
        GrayImage canvas = blankCanvas();
        stampBrushPath(canvas, canvasFrame(), horizontalLine(depth), brush);
        EXPECT_GT(inkSum(canvas), previousInk) << depth;
        previousInk = inkSum(canvas);
    }
}

TEST(Brush, ZeroPressureLeavesThePaperClean) {
    GrayImage canvas = blankCanvas();
    stampBrushPath(canvas, canvasFrame(), horizontalLine(0), BrushModel{});
    EXPECT_EQ(inkSum(canvas), 0);
    // And through a writer: a stroke written with no pressure is blank.
    const auto writer = makeStrokeWriter(WriterKind::Kinematic);
    const WrittenStroke stroke = writer->write({{{0.1, 0.5, 0}, {0.9, 0.5, 0}}}, 1);
    EXPECT_TRUE(stroke.blank);
    EXPECT_EQ(*std::max_element(stroke.scored.pixels.begin(), stroke.scored.pixels.end()), 0);
}

TEST(Brush, AStraightConstantPressureStrokeIsAStraightBarOfTheExpectedWidth) {
    const BrushModel brush;
    for (double depth : {1.0, 2.5, 4.0}) {
        GrayImage canvas = blankCanvas();
        stampBrushPath(canvas, canvasFrame(), horizontalLine(depth), brush);
        const double expected = 2 * footprintRadius(brush, depth);
        for (double xMm = 15; xMm <= 45; xMm += 2.5) {
            const int x = static_cast<int>(xMm * kPixelsPerMm);
            // Anti-aliasing keeps the measured width within a pixel of the footprint's.
            EXPECT_NEAR(columnWidth(canvas, x), expected, 1.0 / kPixelsPerMm)
                << "depth " << depth << " at x " << xMm;
            // Straight: centred on the line at y = 15 mm.
            double moment = 0, mass = 0;
            for (int y = 0; y < canvas.height; ++y) {
                moment += canvas.at(x, y) * (y + 0.5);
                mass += canvas.at(x, y);
            }
            EXPECT_NEAR(moment / mass / kPixelsPerMm, 15, 0.05);
        }
    }
}

TEST(Brush, TheTailTrailsTheMotion) {
    // One press at a point, moving right: the tail points left (behind), not right.
    const BrushModel brush;
    GrayImage canvas = blankCanvas();
    stampBrushPath(canvas, canvasFrame(), {{30, 15, 3}, {30.001, 15, 3}, {30.5, 15, 3}}, brush);
    const int row = static_cast<int>(15 * kPixelsPerMm);
    const double radius = footprintRadius(brush, 3);
    const int behind = static_cast<int>((30 - radius * 1.2) * kPixelsPerMm);
    const int ahead = static_cast<int>((30.5 + radius * 1.2) * kPixelsPerMm);
    EXPECT_GT(canvas.at(behind, row), 0.5f);
    EXPECT_EQ(canvas.at(ahead, row), 0.0f);
}
