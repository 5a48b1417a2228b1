// SPDX-License-Identifier: Apache-2.0
// Brush calibration: a sheet written with a known brush, photographed by the studio's camera
// (perspective, blur, sensor noise), measured and fitted, gives that brush back; profiles
// round-trip; the brush model's inverse and the width matching hold.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "calibration/brush_matching.h"
#include "calibration/brush_profile_file.h"
#include "calibration/calibration_sheet.h"
#include "calibration/line_width_measurement.h"
#include "core/errors.h"
#include "robot/camera.h"
#include "support/test_files.h"

using namespace calligraphy;
using calligraphy::testing::contains;
using calligraphy::testing::errorMessage;

namespace {

double expectedWidth(const BrushModel& brush, double depth) {
    return 2 * footprintRadius(brush, depth);
}

}  // namespace

// Tolerances: k within 3 %, e within 0.03, each width within 0.15 mm + 3 %. The camera sees
// ≈ 2.6 px/mm with σ = 0.7 px of blur, so a line is resolved to a fraction of a pixel only by
// integrating its ink over a few hundred columns; what is left is the resampling's bias.
TEST(Calibration, RecoversAKnownDepthToWidthCurveFromASyntheticPhoto) {
    for (const BrushProfile known : {BrushProfile{1.3, 0.65}, BrushProfile{1.6, 0.9}}) {
        WritingSetup setup = defaultWritingSetup();
        setup.brush = brushFromProfile(known);
        const CalibrationSheet sheet = calibrationSheet(setup.board, defaultCalibrationDepths());
        const double ppm = 10;
        const GrayImage ink = calibrationSheetInk(setup, sheet, ppm);
        const Camera camera = defaultCamera(setup.board);
        ASSERT_GT(camera.noiseSigma, 0);
        const GrayImage photo = capturePhoto(camera, setup.board, ink, ppm, 17);

        const std::vector<LineWidth> widths = measureLineWidths(camera, setup.board, photo, sheet);
        ASSERT_EQ(widths.size(), sheet.depths.size());
        for (const LineWidth& w : widths) {
            const double expected = expectedWidth(setup.brush, w.depth);
            EXPECT_NEAR(w.width, expected, 0.15 + 0.03 * expected) << "depth " << w.depth;
        }
        const BrushProfile fitted = fitBrushProfile(widths);
        EXPECT_NEAR(fitted.radiusGain, known.radiusGain, 0.03 * known.radiusGain);
        EXPECT_NEAR(fitted.radiusExponent, known.radiusExponent, 0.03);
        EXPECT_LT(profileRmsError(fitted, widths), 0.15);
    }
}

TEST(Calibration, FitIsExactOnAPowerLaw) {
    std::vector<LineWidth> widths;
    for (double depth : {0.5, 1.0, 2.0, 4.0}) {
        widths.push_back({depth, 2 * 1.7 * std::pow(depth, 0.75)});
    }
    const BrushProfile fitted = fitBrushProfile(widths);
    EXPECT_NEAR(fitted.radiusGain, 1.7, 1e-12);
    EXPECT_NEAR(fitted.radiusExponent, 0.75, 1e-12);
    EXPECT_NEAR(profileRmsError(fitted, widths), 0, 1e-12);
    EXPECT_TRUE(contains(errorMessage<InputError>([] { fitBrushProfile({{1, 2}}); }), "two"));
    EXPECT_TRUE(contains(errorMessage<InputError>([] {
                             fitBrushProfile({{1, 2}, {1, 2.1}});
                         }),
                         "two different depths"));
}

TEST(Calibration, AMissingLineOrABlankPhotoIsAClearError) {
    const WritingSetup setup = defaultWritingSetup();
    const Camera camera = defaultCamera(setup.board);
    const CalibrationSheet sheet = calibrationSheet(setup.board, {1, 2, 3});
    const GrayImage blank(static_cast<int>(setup.board.width * 4),
                          static_cast<int>(setup.board.height * 4), 0.0f);
    const GrayImage photo = capturePhoto(camera, setup.board, blank, 4, 1);
    EXPECT_TRUE(contains(
        errorMessage<InputError>([&] { measureLineWidths(camera, setup.board, photo, sheet); }),
        "no ink lines found"));
    // Lines written at three depths, measured as if four had been: one is missing.
    const GrayImage ink = calibrationSheetInk(setup, sheet, 4);
    const GrayImage written = capturePhoto(camera, setup.board, ink, 4, 1);
    const CalibrationSheet other = calibrationSheet(setup.board, {1, 2, 3, 4});
    const std::string message =
        errorMessage<InputError>([&] { measureLineWidths(camera, setup.board, written, other); });
    EXPECT_TRUE(contains(message, "were the same --depths written?")) << message;
    // A brush so wide that its deepest lines merge is told to use fewer or shallower depths.
    WritingSetup wide = setup;
    wide.brush = brushFromProfile({4.0, 0.9});
    const GrayImage merged =
        capturePhoto(camera, setup.board, calibrationSheetInk(wide, other, 4), 4, 1);
    const std::string tooWide =
        errorMessage<InputError>([&] { measureLineWidths(camera, setup.board, merged, other); });
    EXPECT_TRUE(contains(tooWide, "fewer or shallower --depths")) << tooWide;
    EXPECT_TRUE(contains(errorMessage<InputError>([&] {
                             calibrationSheet(setup.board, {1, -1});
                         }),
                         "depth -1.000 mm"));
    EXPECT_TRUE(contains(errorMessage<InputError>(
                             [&] { calibrationSheet(setup.board, std::vector<double>(20, 1.0)); }),
                         "do not fit"));
}

TEST(BrushProfile, FileRoundTripsAndRefusesNonsense) {
    BrushProfileRecord record;
    record.profile = {1.45, 0.7};
    record.measurements = {{1, 2.9}, {2, 4.7}};
    record.rmsError = 0.04;
    record.source = "photo.png";
    const BrushProfile back = parseBrushProfileJson(brushProfileJson(record), "b.json");
    EXPECT_EQ(back.radiusGain, 1.45);
    EXPECT_EQ(back.radiusExponent, 0.7);
    const BrushModel brush = brushFromProfile(back);
    EXPECT_EQ(brush.radiusGain, 1.45);
    EXPECT_EQ(brush.tailLength, BrushModel{}.tailLength);

    EXPECT_TRUE(contains(errorMessage<InputError>([] { parseBrushProfileJson("{", "b.json"); }),
                         "b.json: not valid JSON"));
    EXPECT_TRUE(contains(
        errorMessage<InputError>([] { parseBrushProfileJson(R"({"format":"x"})", "b.json"); }),
        "not a brush profile"));
    EXPECT_TRUE(contains(errorMessage<InputError>([] {
                             parseBrushProfileJson(
                                 R"({"format":"calligraphy-brush-profile","version":1,"k":1})",
                                 "b.json");
                         }),
                         "\"e\" must be a number"));
    EXPECT_TRUE(contains(
        errorMessage<InputError>([] {
            parseBrushProfileJson(
                R"({"format":"calligraphy-brush-profile","version":1,"k":-1,"e":0.5})", "b.json");
        }),
        "radius gain k must be a positive"));
}

TEST(BrushMatching, TheRealBrushWritesTheSimulatedWidths) {
    const BrushModel simulated;
    const BrushModel real = brushFromProfile({1.2, 0.6});
    for (double depth : {0.3, 1.0, 2.5}) {
        EXPECT_NEAR(depthForRadius(simulated, footprintRadius(simulated, depth)), depth, 1e-12);
    }
    EXPECT_EQ(depthForRadius(simulated, 0), 0);
    StrokeTrajectory trajectory;
    trajectory.points = {{0.1, 0.5, 0.5}, {0.5, 0.5, 1.5}, {0.9, 0.5, 2.5}};
    const StrokeTrajectory matched = matchBrushWidth(trajectory, simulated, real, 1.0);
    for (std::size_t i = 0; i < trajectory.points.size(); ++i) {
        EXPECT_EQ(matched.points[i].x, trajectory.points[i].x);
        const double want = footprintRadius(simulated, trajectory.points[i].pressure);
        const double got = footprintRadius(real, matched.points[i].pressure);
        if (matched.points[i].pressure < kMaxPressure) {
            EXPECT_NEAR(got, want, 1e-9);
        } else {
            EXPECT_LT(got, want);  // clamped: the thin brush writes as wide as it can
        }
    }
    EXPECT_GT(matched.points[0].pressure, trajectory.points[0].pressure);  // a thinner brush
}

// What a hostile probe found: an upside-down photo was told "fewer or shallower --depths", and
// a photo of ten lines was measured as the two depths asked for.
TEST(Calibration, AnUpsideDownPhotoOrAnotherNumberOfLinesIsNamed) {
    const WritingSetup setup = defaultWritingSetup();
    const Camera camera = defaultCamera(setup.board);
    const CalibrationSheet sheet = calibrationSheet(setup.board, defaultCalibrationDepths());
    const GrayImage photo =
        capturePhoto(camera, setup.board, calibrationSheetInk(setup, sheet, 4), 4, 1);
    GrayImage turned = photo;
    std::reverse(turned.pixels.begin(), turned.pixels.end());  // 180°
    const std::string upsideDown =
        errorMessage<InputError>([&] { measureLineWidths(camera, setup.board, turned, sheet); });
    EXPECT_TRUE(contains(upsideDown, "looks upside down")) << upsideDown;
    EXPECT_FALSE(contains(upsideDown, "fewer or shallower")) << upsideDown;

    // Ten lines thin enough to stay apart at their 10 mm pitch.
    const CalibrationSheet ten =
        calibrationSheet(setup.board, {0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.1, 1.2});
    const GrayImage tenLines =
        capturePhoto(camera, setup.board, calibrationSheetInk(setup, ten, 4), 4, 1);
    for (const std::vector<double>& asked :
         {std::vector<double>{0.5, 1}, std::vector<double>{0.5, 1, 2, 3, 4, 5}}) {
        const std::string message = errorMessage<InputError>([&] {
            measureLineWidths(camera, setup.board, tenLines, calibrationSheet(setup.board, asked));
        });
        EXPECT_TRUE(contains(message, "10 ink line(s) found across the sheet, but --depths names " +
                                          std::to_string(asked.size())))
            << message;
    }

    // The sheet written deepest first, measured as written shallowest first: thinner as deeper.
    const CalibrationSheet reversed = calibrationSheet(setup.board, {5, 3, 1});
    const GrayImage turnedRound =
        capturePhoto(camera, setup.board, calibrationSheetInk(setup, reversed, 4), 4, 1);
    const std::string round = errorMessage<InputError>([&] {
        measureLineWidths(camera, setup.board, turnedRound,
                          calibrationSheet(setup.board, {1, 3, 5}));
    });
    EXPECT_TRUE(contains(round, "grow thinner as --depths deepen")) << round;
    EXPECT_TRUE(contains(upsideDown, "grow thinner as --depths deepen")) << upsideDown;
    // The photo as taken still measures.
    EXPECT_EQ(measureLineWidths(camera, setup.board, photo, sheet).size(), 6u);
}
