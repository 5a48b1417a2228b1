// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <vector>

#include "learning/brushwork.h"
#include "learning/path_genome.h"
#include "robot/writing_setup.h"
#include "strokes/stroke_class.h"
#include "strokes/stroke_dataset.h"
#include "trajectory/smooth_path.h"
#include "trajectory/stroke_trajectory.h"

namespace calligraphy {

/// A path reduced to its shape: centred on its bounding box, the longer side scaled to 1, and
/// resampled to kShapePoints points by arc length, in writing order (x right, y up).
inline constexpr int kShapePoints = 16;
struct PathShape {
    std::vector<double> x, y;
};

/// What real strokes of a class say about how the class is written, from the TRAINING split
/// (never a model: the learner is only judged by these, it never starts from one):
///  - true-scale extents: with the 1024-unit font box as the γ-mm stroke box (60 mm), the 5 %
///    and 95 % quantiles of the outline's longer side and of its width/height;
///  - the medians' shapes in writing order, for the direction of writing;
///  - how much real strokes differ (meanPairwiseDifference of the class's first 25 test
///    strokes, as quality.json reports it), the variety a gallery is asked for.
struct StrokePriors {
    StrokeClass stroke = StrokeClass::Heng;
    double lengthLowMm = 0, lengthHighMm = 0;
    double aspectLow = 0, aspectHigh = 0;
    double widthLowMm = 0, widthHighMm = 0;  ///< outline area / median length
    /// 95 % quantile of the widest place of the outline: twice the largest distance from a
    /// median point to the outline. What keeps a learnt stroke from ending in a blob.
    double peakWidthHighMm = 0;
    /// 95 % quantile of the medians' total turning (totalTurning of their shapes, radians): a
    /// 横 barely turns, a 竖折折钩 turns about 3.5 rad; a wavy bar or a curl turns more than its
    /// class ever does.
    double turningHigh = 0;
    std::vector<PathShape> medians;  ///< up to 120
    double realDiversity = 0;
    /// The width profile, blob limits and shapes a written stroke's brushwork is held against.
    BrushworkReference brushwork;
};

StrokePriors measureStrokePriors(const StrokeDataset& dataset, StrokeClass stroke,
                                 double gammaMm = 60.0);

/// The side of the box (as a fraction of the γ-mm stroke frame) the class's strokes are learnt in:
/// the class's 95 % length, so that no mean point lies further apart than real strokes reach
/// (the auto-encoder's score cannot see size); between 0.1 and 1.
double strokeBoxScale(const StrokePriors& priors, double gammaMm);

/// The shape of a polyline given as parallel x, y arrays (at least one point).
PathShape pathShape(const std::vector<double>& x, const std::vector<double>& y);

/// The range each of the T − 1 equal-length segments of the class's real medians heads in
/// (HeadingRange): the 10 % and 90 % quantiles of the medians' headings there, about their circular
/// mean, widened by `margin` radians at each end (at most one turn wide). Empty when the priors
/// have no medians. Statistics of where the class's strokes run — 横 rightwards, 竖 down, a hook
/// at the end — never one stroke's path.
inline constexpr double kHeadingMargin = 0.25;  ///< rad (14°) beyond the real strokes' range
std::vector<HeadingRange> segmentHeadingRanges(const StrokePriors& priors, int points,
                                               double margin = kHeadingMargin);

/// The fraction of the class's real medians that `shape` follows better forwards than
/// backwards (mean point distance), in [0, 1]: 1 = written in the class's direction.
double directionAgreement(const PathShape& shape, const StrokePriors& priors);

/// How far outside the class's 5–95 % true-scale range a stroke of this ink extent (mm) and
/// brush width (mm; 0 = not known) lies, in log units summed over length, aspect and width;
/// 0 inside. `margin` narrows the range by that fraction
/// at each end (the fitness aims inside it, so that samples land in it).
double extentExcess(double widthMm, double heightMm, double strokeWidthMm,
                    const StrokePriors& priors, double margin = 0.0);

/// The sum of the absolute angles between consecutive segments of a shape (radians).
double totalTurning(const PathShape& shape);
/// How far (log units) a path turning `turning` radians lies beyond the class's 95 % total
/// turning; 0 inside or when unknown.
double turningExcess(double turning, const StrokePriors& priors);

/// How far (log units) a stroke whose widest place is `peakWidthMm` lies beyond the class's
/// 95 % widest place, narrowed by `margin`; 0 inside or when either is unknown.
double peakWidthExcess(double peakWidthMm, const StrokePriors& priors, double margin = 0.0);

/// The pen path against the ink it leaves (a stroke is written once, without retracing).
struct StrokeMotion {
    double pathMm = 0;        ///< length of the whole path the brush tip travels on the paper
    double centreLineMm = 0;  ///< the part of it that lays new ink: not within half a brush
                              ///< radius of where the tip already passed (further back than
                              ///< two radii along the path)
    double retrace() const { return centreLineMm > 0 ? pathMm / centreLineMm : 1.0; }
    double strokeWidthMm = 0;  ///< twice the brush's mean radius where it inks
    double peakWidthMm = 0;    ///< twice the brush's largest radius
    /// The brush's width (twice its radius, 0 where it is off the paper) at the width stations
    /// along the path (widthStationFraction): the stroke's width profile.
    WidthProfileMm widthProfileMm{};
    PathShape shape;  ///< the path's shape, for directionAgreement
};

/// Measures a trajectory as the writer's set-up would write it (the SmoothPath through its
/// ordered points, Eq. 15 to millimetres, the brush's radius at each pressure).
StrokeMotion measureStrokeMotion(const StrokeTrajectory& trajectory, const WritingSetup& setup);
/// The same on the trajectory's SmoothPath, already built (the learner writes along it too).
StrokeMotion measureStrokeMotion(const SmoothPath& path, const WritingSetup& setup);

}  // namespace calligraphy
