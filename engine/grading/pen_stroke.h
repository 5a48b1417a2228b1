// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "grading/path_measures.h"
#include "robot/stroke_writer.h"
#include "strokes/stroke_dataset.h"
#include "trajectory/stroke_trajectory.h"

namespace calligraphy::grading {

/// One sampled point of a stroke as a student wrote it: position in font units (the 1024 em
/// box, y up, as the dataset's medians), the pen's pressure in [0, 1] as a tablet reports it
/// (a mouse gives a fixed value), and the time in seconds since any fixed moment (the pen's
/// clock; only differences count).
struct PenPoint {
    double x = 0;
    double y = 0;
    double pressure = 0.5;
    std::optional<double> time;
};

using PenStroke = std::vector<PenPoint>;

/// The positions alone (for the quiz check).
Path positionsOf(const PenStroke& stroke);

/// validateWrittenPath on the positions, and: a pressure outside [0, 1] or not finite, a time
/// not finite, times given for some points and not for others, or a time earlier than the
/// point before's. InputError naming `what` and the point.
void validatePenStroke(const PenStroke& stroke, const std::string& what);

/// Seconds from the first point to the last; nullopt without times.
std::optional<double> strokeDuration(const PenStroke& stroke);

/// How a written stroke becomes brushwork: the em box is the writer's stroke box (u = x / 1024,
/// v = (y + 124) / 1024, clamped to it), and pressure p ∈ [0, 1] lays a belly of radius
/// 2·p·w, w being the target stroke's mean half-width (outline area / median length / 2,
/// font units) — so p = 0.5 writes the stroke as wide as the font's, p = 1 twice as wide — at
/// the brush depth the writer's brush needs for that radius (depthForRadius), in the paper's
/// pressure units. The stroke is resampled to `points` points evenly by arc length (pressure
/// interpolated) so that a 1 kHz tablet and a coarse mouse are written alike.
struct BrushworkSettings {
    int points = 48;
    double fallbackHalfWidth = 32;  ///< font units, for a target stroke without an outline
};

/// The target stroke's mean half-width in font units (see BrushworkSettings); `fallback` when
/// it has no outline or median.
double meanHalfWidth(const StrokeRecord& stroke, double fallback);

/// A median (font units, in writing order) as a pen stroke written at an even `pressure`, a
/// point every 10 font units: how the robot writes a real stroke's centre line with the brush
/// (the verdict's yardstick, GradingModels::brushReferenceScores, and the studio's hint).
/// Empty for a median shorter than 2 points or of no length.
PenStroke medianPenStroke(const Polyline& median, double pressure = 0.5);

/// The written stroke as the robot's trajectory (as-given order) for `setup`'s brush and box.
StrokeTrajectory trajectoryOfPenStroke(const PenStroke& stroke, double halfWidthUnits,
                                       const WritingSetup& setup,
                                       const BrushworkSettings& settings = {});

}  // namespace calligraphy::grading
