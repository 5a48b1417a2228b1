// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <string>
#include <vector>

#include "characters/outline_width.h"
#include "characters/procrustes.h"
#include "robot/writing_setup.h"
#include "strokes/stroke_dataset.h"
#include "trajectory/stroke_trajectory.h"

namespace calligraphy {

/// How a model's stroke is laid onto a character's stroke.
struct PlacementSettings {
    /// Points along both paths for the fit, spaced by arc length.
    int fitSamples = 64;
    /// Rounds of symmetric closest-point refinement after the arc-length fit (0: the arc-length
    /// Procrustes fit alone). Measured on the benchmark set (docs/characters.md).
    int closestPointIterations = 10;
    /// How much of the model's own pressure profile survives (0: the width the outline has; 1:
    /// the outline's width times the model's pressure over its mean). Measured on the benchmark
    /// set (docs/characters.md).
    double modelPressureWeight = 0.0;
    /// How far each of the model's points moves from where the similarity put it onto the
    /// character's median (0: the rigid fit alone; 1: onto the median). The glyph says where
    /// its strokes run — a 横折钩 of 永 has a short bar, one of 司 a long one, which no
    /// similarity of one learnt path can both match — while the model's points keep their own
    /// spacing along the stroke, its writing order and its pressures. Each point goes to its
    /// own nearest median point, in order along the median (a monotone matching: the points
    /// stay in writing order), the first and last to the median's ends. Measured on the
    /// benchmark set (docs/characters.md).
    double followMedian = 0.8;
    /// The leading fractions of the model's path to try (by arc length); the one whose placed
    /// path lies closest to the median, both ways, is kept. {1}: the whole model. A class that
    /// stands in for a type with less to it (横折钩 writing 横折, without the hook) tries shorter
    /// prefixes (composeCharacter).
    std::vector<double> prefixes{1.0};
};

/// A model stroke placed on a character's stroke.
struct PlacedTrajectory {
    StrokeTrajectory trajectory;    ///< the unit character frame (em box, y up), as-given order
    SimilarityTransform placement;  ///< model stroke frame → font units
    double fitResidual = 0;         ///< relativeResidual of the fit (0 = the median exactly)
    double prefix = 1;              ///< the fraction of the model's path placed
};

/// Places `model` (in writing order, the stroke frame of TrajectoryPoint) onto the stroke whose
/// median and width profile are given (font units):
///   1. both paths are resampled by arc length — the model's as the writer draws it (its
///      Catmull-Rom spline), the median as given — and matched point for point in writing
///      order, so the model's first point lands at the median's start (the writing direction is
///      the median's);
///   2. the least-squares similarity (no reflection) maps the model's points into font units,
///      then refined by symmetric closest points (refineByClosestPoints), so that a model whose
///      path runs over itself still lies along the median;
///   3. each point moves settings.followMedian of the way onto its matched median point;
///   4. each point's pressure comes from the outline's half-width where the median passes
///      nearest to it, turned into the brush depth whose belly has that radius in the
///      character box of `setup` (font units × γ / 1024 mm), times the model's relative pressure
///      to the power settings.modelPressureWeight; clamped to the writable range, as are the
///      points to the character box.
/// std::invalid_argument for a model of fewer than 2 points or an empty profile.
PlacedTrajectory placeStroke(const std::vector<TrajectoryPoint>& model, const WidthProfile& profile,
                             const WritingSetup& setup, const PlacementSettings& settings = {});

/// The stroke-order quiz check (grading/quiz_check.h) of a placed stroke — its path as the
/// writer draws it, the spline through its points, in font units — against stroke `stroke` of
/// `character` and its later strokes: the id of the first rule it fails, "none" when it is
/// still written as that stroke (a stroke without a median counts as accepted).
std::string placedQuizProblem(const StrokeTrajectory& placed, const CharacterRecord& character,
                              std::size_t stroke);

/// The pressure at which the set-up's brush lays a belly `halfWidthUnits` font units wide in its
/// character box (γ mm for the em box's 1024 units), clamped to [0, 5].
double pressureForHalfWidth(double halfWidthUnits, const WritingSetup& setup);

}  // namespace calligraphy
