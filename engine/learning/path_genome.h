// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstddef>
#include <vector>

#include "core/random.h"
#include "learning/de_problem.h"
#include "trajectory/stroke_trajectory.h"

namespace calligraphy {

/// The class fitness's trajectory model (docs/learner.md): a normal over the pen's *path* rather
/// than over T free points. A model is a start, T − 1 segments each with its own heading and
/// length, and T pressures, each a mean with a standard deviation:
///
///   point 0 = (x₀, y₀);  point t = point t−1 + ℓ_t (cos h_t, sin h_t)
///
/// Why: with free points (Eq. 11–13) every sample jitters each point on its own, so a wide
/// spread turns a stroke into a zig-zag and DE buys ink by scrubbing back and forth over it.
/// Along a path the points are ordered by construction and a sample varies as a writer does — a
/// longer bar, a steeper fold, another slant — its shape holding together. Each segment's
/// heading is its own (not a turn from the last), so that DE's crossover, which swaps single
/// coordinates between models, changes one segment and not the whole rest of the stroke: with
/// turns the population hardly converged (measured: 横撇 recognised in 0–8 % of its gallery with
/// turns, 44–92 % with headings). Still a multivariate normal with a diagonal Σ (Eq. 12), still 6T
/// numbers learnt by DE; only the coordinates differ.
///
/// The DE vector ω (6T numbers), mean half then spread half, each in the order
///   x₀, y₀, h₁ … h_{T−1}, ℓ₁ … ℓ_{T−1}, p₀ … p_{T−1}
/// Bounds (pathGenomeBounds, `box` as for trajectoryModelBounds):
///   x₀, y₀ ∈ [0, box];  h ∈ [−2π, 2π] or its segment's HeadingRange;  ℓ ∈ [0, box];
///   p ∈ [pathPressureFloor, 5]
///   σ of x₀, y₀, ℓ ∈ [0, kMaxPathSpread·box];  σ of h ∈ [0, kMaxAngleSpread];
///   σ of p ∈ [0, kMaxPathPressureSpread]
/// A heading's generic range is two turns wide so that a class's range around ±π (a segment
/// written leftwards) is one interval within it.
inline constexpr double kMaxAngleSpread = 0.15;  ///< rad (9°) of slant or fold per sample
inline constexpr double kMaxPathSpread = 0.06;   ///< of the box, for the start and lengths
/// Of the pressure (0–5): wider, one sample in five pressed a full unit harder ends in a blob.
inline constexpr double kMaxPathPressureSpread = 0.5;
/// The least pressure at a point inside the stroke (not its ends): a brush that lifts in the
/// middle of a stroke writes two strokes, which no class is.
inline constexpr double kMinInnerPressure = 0.3;

/// The pressure range of point t of T: [0, 5] at the ends, [kMinInnerPressure, 5] inside.
double pathPressureFloor(std::size_t t, std::size_t points);

/// The headings (radians) one segment of a class's strokes takes: the class fitness bounds each
/// segment's mean heading to the range real strokes of the class take at that fraction of their
/// length (segmentHeadingRanges in stroke_priors.h), so that DE searches strokes written in
/// the class's direction, its folds in order and its hook at the end. A range, never a path:
/// where in it the stroke runs, how long each segment is, its pressure and its spread the
/// learner finds. low ≤ high, high − low ≤ 2π, both within [−2π, 2π].
struct HeadingRange {
    double low = 0, high = 0;
};

/// Index ranges of one half of ω for T points.
struct PathGenomeLayout {
    std::size_t points;
    std::size_t startX() const { return 0; }
    std::size_t startY() const { return 1; }
    std::size_t heading(std::size_t segment) const { return 2 + segment; }  ///< 0 … T−2
    std::size_t length(std::size_t segment) const { return 1 + points + segment; }
    std::size_t pressure(std::size_t t) const { return 2 * points + t; }
    std::size_t half() const { return 3 * points; }
};

/// 6T; std::invalid_argument for T < 2.
std::size_t pathGenomeDimension(int points);
/// `headings`: T − 1 ranges, or empty for the generic [−2π, 2π]; std::invalid_argument when
/// their count or order is wrong.
DeBounds pathGenomeBounds(int points, double box = 1.0,
                          const std::vector<HeadingRange>& headings = {});

/// The pen path of one parameter half (means, or one sample's values): T points, not clamped.
std::vector<TrajectoryPoint> pathGenomePoints(const std::vector<double>& values, std::size_t offset,
                                              int points);

/// One sample (Eq. 13 in the path's coordinates): each of the 3T parameters drawn from its
/// normal in ω's order, lengths kept ≥ 0, then the path built and every point clamped into the
/// writable range (x, y ∈ [0, 1], pressure ∈ [0, 5]).
StrokeTrajectory samplePathGenome(const std::vector<double>& omega, PointOrder order,
                                  Random& random);

/// The per-point standard deviations of the samples' (x, y, pressure), estimated from 256
/// samples with a fixed seed: what the envelope views and model.json show of the spread.
std::vector<TrajectoryPoint> pathGenomePointSpread(const std::vector<double>& omega);

/// A random path model of a stroke's size within `bounds` (pathGenomeBounds): a total length
/// drawn from [lowLength, box] split into T − 1 uneven segments; each heading uniform in its
/// segment's range where the bounds give one, else a walk of gentle turns and now and then a
/// sharp one (a fold or a hook); pressures 0.4–2.5 (within their bounds), spreads uniform in their
/// bounds; shifted so its mean path lies inside the box. A prior of "a stroke of this size", never
/// a real stroke.
std::vector<double> randomPathGenome(int points, const DeBounds& bounds, double lowLength,
                                     Random& random);
/// The same within the generic bounds of a `box`.
std::vector<double> randomPathGenome(int points, double box, double lowLength, Random& random);

}  // namespace calligraphy
