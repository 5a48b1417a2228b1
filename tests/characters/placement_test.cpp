// SPDX-License-Identifier: Apache-2.0
// Placement: the Procrustes fit recovers a known similarity, keeps the writing direction, never
// mirrors, and turns the outline's width into the brush's pressure.

#include <gtest/gtest.h>

#include <cmath>

#include "characters/character_writer.h"
#include "characters/em_square.h"
#include "characters/outline_width.h"
#include "characters/procrustes.h"
#include "characters/stroke_blob_check.h"
#include "characters/stroke_placement.h"
#include "core/errors.h"
#include "robot/brush.h"
#include "strokes/dataset_file.h"
#include "trajectory/smooth_path.h"

namespace calligraphy {
namespace {

// A bent stroke in the stroke frame: right, then down and left (no symmetry a mirror could hide).
const std::vector<TrajectoryPoint> kModel{{0.1, 0.8, 1.0}, {0.35, 0.82, 2.0}, {0.6, 0.8, 2.0},
                                          {0.7, 0.6, 2.0}, {0.6, 0.35, 2.0},  {0.45, 0.2, 1.0}};

// Placement by the rigid fit with the outline's width alone (no model pressure, no following
// of the median).
PlacementSettings outlineOnly() {
    PlacementSettings settings;
    settings.modelPressureWeight = 0;
    settings.followMedian = 0;
    return settings;
}

// A profile whose median is the model's spline mapped by `transform`, with a constant width.
WidthProfile profileThrough(const SimilarityTransform& transform, double halfWidth) {
    const SmoothPath path(kModel);
    WidthProfile profile;
    for (int i = 0; i < 200; ++i) {
        const TrajectoryPoint p = path.at(path.length() * i / 199);
        profile.median.push_back(transform.apply({p.x, p.y}));
        profile.halfWidth.push_back(halfWidth);
    }
    profile.typicalHalfWidth = halfWidth;
    return profile;
}

TEST(Procrustes, RecoversAKnownSimilarity) {
    SimilarityTransform known;
    known.scale = 640;
    known.rotation = 0.7;
    known.tx = 180;
    known.ty = -40;
    std::vector<PlanePoint> from, to;
    for (const TrajectoryPoint& p : kModel) {
        from.push_back({p.x, p.y});
        to.push_back(known.apply({p.x, p.y}));
    }
    const SimilarityTransform fitted = fitSimilarity(from, to);
    EXPECT_NEAR(fitted.scale, known.scale, 1e-9 * known.scale);
    EXPECT_NEAR(fitted.rotation, known.rotation, 1e-12);
    EXPECT_NEAR(fitted.tx, known.tx, 1e-9);
    EXPECT_NEAR(fitted.ty, known.ty, 1e-9);
    EXPECT_NEAR(relativeResidual(from, to, fitted), 0, 1e-12);
}

TEST(Procrustes, NeverReflects) {
    // The mirror image of a bent path: the best similarity cannot reproduce it.
    std::vector<PlanePoint> from, mirrored;
    for (const TrajectoryPoint& p : kModel) {
        from.push_back({p.x, p.y});
        mirrored.push_back({-p.x, p.y});
    }
    EXPECT_GT(relativeResidual(from, mirrored, fitSimilarity(from, mirrored)), 0.3);
}

TEST(Placement, PlacesTheModelOntoATransformedMedian) {
    SimilarityTransform known;
    known.scale = 700;
    known.rotation = -0.4;
    known.tx = 250;
    known.ty = 200;
    const WritingSetup setup = characterWritingSetup();
    const PlacedTrajectory placed =
        placeStroke(kModel, profileThrough(known, 40), setup, outlineOnly());
    EXPECT_NEAR(placed.placement.scale, known.scale, 0.01 * known.scale);
    EXPECT_NEAR(placed.placement.rotation, known.rotation, 0.01);
    EXPECT_NEAR(placed.placement.tx, known.tx, 5);
    EXPECT_NEAR(placed.placement.ty, known.ty, 5);
    EXPECT_LT(placed.fitResidual, 0.01);
    // Each point where the transform puts it, in the character frame; first point first.
    ASSERT_EQ(placed.trajectory.points.size(), kModel.size());
    for (std::size_t i = 0; i < kModel.size(); ++i) {
        const PlanePoint font = known.apply({kModel[i].x, kModel[i].y});
        EXPECT_NEAR(placed.trajectory.points[i].x, font.x / 1024, 0.005) << i;
        EXPECT_NEAR(placed.trajectory.points[i].y, (font.y + 124) / 1024, 0.005) << i;
    }
}

TEST(Placement, KeepsTheMediansWritingDirection) {
    // A model written left to right placed on a median written right to left: the fit turns it
    // round, so that the model's first point lands where the median starts.
    const std::vector<TrajectoryPoint> rightwards{
        {0.1, 0.5, 1}, {0.3, 0.52, 2}, {0.5, 0.53, 2}, {0.7, 0.54, 2}, {0.9, 0.55, 1}};
    WidthProfile profile;
    for (int i = 0; i <= 20; ++i) {
        profile.median.push_back({800.0 - 30.0 * i, 300.0 + 2.5 * i});
        profile.halfWidth.push_back(40);
    }
    profile.typicalHalfWidth = 40;
    const PlacedTrajectory placed = placeStroke(rightwards, profile, characterWritingSetup());
    EXPECT_NEAR(placed.trajectory.points.front().x * 1024, 800, 5);
    EXPECT_NEAR(placed.trajectory.points.front().y * 1024 - 124, 300, 5);
    EXPECT_NEAR(placed.trajectory.points.back().x * 1024, 200, 5);
    EXPECT_NEAR(placed.placement.rotation, std::atan2(50, -600) - std::atan2(0.05, 0.8), 0.01);
}

TEST(Placement, AStandInWithMoreToItPlacesOnlyThePartTheStrokeHas) {
    // A 横折钩-like model (bar, fold, down, then a hook back left) onto a 横折-like median: the
    // model's first three parts, without the hook.
    const std::vector<TrajectoryPoint> hooked{{0.1, 0.8, 2.0}, {0.5, 0.8, 2.0}, {0.8, 0.8, 2.0},
                                              {0.8, 0.5, 2.0}, {0.8, 0.2, 2.0}, {0.6, 0.3, 2.0}};
    WidthProfile fold;
    for (int i = 0; i <= 100; ++i) {  // right along y = 800, then down x = 800 to y = 300
        const double t = i / 100.0;
        fold.median.push_back(t < 0.5 ? PlanePoint{100 + 1400 * t, 800}
                                      : PlanePoint{800, 800 - 1000 * (t - 0.5)});
        fold.halfWidth.push_back(30);
    }
    fold.typicalHalfWidth = 30;
    const WritingSetup setup = characterWritingSetup();
    PlacementSettings whole = outlineOnly();
    PlacementSettings prefixes = whole;
    prefixes.prefixes = {0.6, 0.7, 0.8, 0.9, 1.0};
    const PlacedTrajectory all = placeStroke(hooked, fold, setup, whole);
    const PlacedTrajectory part = placeStroke(hooked, fold, setup, prefixes);
    EXPECT_EQ(all.prefix, 1.0);
    EXPECT_LT(part.prefix, 1.0);
    EXPECT_GE(part.prefix, 0.7);
    // The placed part ends on the fold's downstroke, not hooked back to its left.
    const TrajectoryPoint end = part.trajectory.points.back();
    EXPECT_NEAR(fontUnitsOf({end.x, end.y}).x, 800, 40);
    EXPECT_LT(fontUnitsOf({end.x, end.y}).y, 450);
    EXPECT_THROW(placeStroke(hooked, fold, setup,
                             [] {
                                 PlacementSettings none;
                                 none.prefixes.clear();
                                 return none;
                             }()),
                 std::invalid_argument);
}

TEST(Placement, FollowingTheMedianTakesTheGlyphsFoldWhereTheGlyphHasIt) {
    // The bent model onto an L-shaped median whose bar is much longer than the model's: no
    // similarity fits both parts, so the rigid fit cuts across; following the median, the
    // placed stroke runs along it, ends on its ends and keeps its writing order.
    WidthProfile ell;
    for (int i = 0; i <= 100; ++i) {  // right along y = 800 for 600 units, then down 200
        const double t = i / 100.0;
        ell.median.push_back(t < 0.75 ? PlanePoint{100 + 800 * t, 800}
                                      : PlanePoint{700, 800 - 800 * (t - 0.75)});
        ell.halfWidth.push_back(30);
    }
    ell.typicalHalfWidth = 30;
    const WritingSetup setup = characterWritingSetup();
    const auto farthestFromMedian = [&](const PlacedTrajectory& placed) {
        double farthest = 0;
        for (const TrajectoryPoint& p : placed.trajectory.points) {
            const PlanePoint font = fontUnitsOf({p.x, p.y});
            const PlanePoint& q = ell.median[nearestIndex(ell.median, font)];
            farthest = std::max(farthest, std::hypot(font.x - q.x, font.y - q.y));
        }
        return farthest;
    };
    PlacementSettings follow = outlineOnly();
    follow.followMedian = 1;
    const PlacedTrajectory rigid = placeStroke(kModel, ell, setup, outlineOnly());
    const PlacedTrajectory along = placeStroke(kModel, ell, setup, follow);
    EXPECT_GT(farthestFromMedian(rigid), 60);
    EXPECT_LT(farthestFromMedian(along), 12);
    ASSERT_GT(along.trajectory.points.size(), kModel.size());  // resampled to take the fold
    const PlanePoint first =
        fontUnitsOf({along.trajectory.points.front().x, along.trajectory.points.front().y});
    const PlanePoint last =
        fontUnitsOf({along.trajectory.points.back().x, along.trajectory.points.back().y});
    EXPECT_NEAR(first.x, 100, 2);
    EXPECT_NEAR(first.y, 800, 2);
    EXPECT_NEAR(last.x, 700, 2);
    EXPECT_NEAR(last.y, 600, 2);
    // Halfway: each point half the way from the rigid fit's spline to the median.
    PlacementSettings half = follow;
    half.followMedian = 0.5;
    const double between = farthestFromMedian(placeStroke(kModel, ell, setup, half));
    EXPECT_GT(between, farthestFromMedian(along));
    EXPECT_LT(between, farthestFromMedian(rigid));
}

TEST(Placement, PressureLaysTheOutlinesWidth) {
    const WritingSetup setup = characterWritingSetup();
    for (const double halfWidth : {20.0, 45.0, 70.0}) {
        const double pressure = pressureForHalfWidth(halfWidth, setup);
        const double radiusMm =
            footprintRadius(setup.brush, pressure * setup.mapping.depthPerPressure);
        EXPECT_NEAR(radiusMm, halfWidth * setup.mapping.gamma / 1024, 1e-6) << halfWidth;
    }
    SimilarityTransform known;
    known.scale = 600;
    known.tx = 200;
    known.ty = 100;
    const PlacedTrajectory placed =
        placeStroke(kModel, profileThrough(known, 45), setup, outlineOnly());
    for (const TrajectoryPoint& p : placed.trajectory.points) {
        EXPECT_NEAR(p.pressure, pressureForHalfWidth(45, setup), 1e-9);
    }
}

// The galleries' blob check for written characters: 永's strokes and 爝's short ones placed along
// their glyph are strokes; a stroke squeezed into a hard-pressed dot is a blob.
TEST(Placement, AStrokePlacedAlongItsGlyphIsNoBlobAndAPressedDotIs) {
    const StrokeDataset& dataset = defaultDataset();
    const WritingSetup setup = characterWritingSetup();
    const PlacementSettings settings;
    for (const char* hanzi : {"永", "爝"}) {
        const CharacterRecord& record = dataset.characters()[*dataset.findCharacter(hanzi)];
        for (std::size_t s = 0; s < record.strokes.size(); ++s) {
            const WidthProfile profile = strokeWidthProfile(record.strokes[s]);
            std::vector<TrajectoryPoint> alongMedian;
            for (const PlanePoint& p : resampleByArcLength(profile.median, 8)) {
                const PlanePoint unit = characterFrameOf(p);
                alongMedian.push_back({unit.x, unit.y, 1.0});
            }
            const PlacedTrajectory placed = placeStroke(alongMedian, profile, setup, settings);
            EXPECT_FALSE(placedStrokeIsBlob(placed.trajectory, record.strokes[s], setup))
                << hanzi << " stroke " << s + 1;
        }
    }
    const StrokeRecord& bar = dataset.characters()[*dataset.findCharacter("一")].strokes[0];
    StrokeTrajectory dot;
    dot.order = PointOrder::AsGiven;
    for (int k = 0; k < 4; ++k) {
        dot.points.push_back({0.5 + 0.004 * k, 0.5, kMaxPressure});
    }
    EXPECT_TRUE(placedStrokeIsBlob(dot, bar, setup));
    EXPECT_FALSE(placedStrokeIsBlob(StrokeTrajectory{}, bar, setup));
}

TEST(CharacterBox, RefusesABoxTheArmCannotReachNamingThePoint) {
    EXPECT_NO_THROW(characterWritingSetup(60));
    try {
        characterWritingSetup(400);
        FAIL() << "a 400 mm box was accepted";
    } catch (const InputError& error) {
        const std::string message = error.what();
        EXPECT_NE(message.find("character box of 400 mm"), std::string::npos) << message;
        EXPECT_NE(message.find("unreachable"), std::string::npos) << message;
    }
    EXPECT_THROW(characterWritingSetup(0), InputError);
    EXPECT_THROW(characterWritingSetup(std::nan("")), InputError);
}

}  // namespace
}  // namespace calligraphy
