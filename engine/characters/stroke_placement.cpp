// SPDX-License-Identifier: Apache-2.0
#include "characters/stroke_placement.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "characters/em_square.h"
#include "grading/quiz_check.h"
#include "robot/brush.h"
#include "trajectory/smooth_path.h"

namespace calligraphy {

std::string placedQuizProblem(const StrokeTrajectory& placed, const CharacterRecord& character,
                              std::size_t stroke) {
    if (character.strokes.at(stroke).median.size() < 2) {
        return "none";  // a dot without a median: nothing to check against
    }
    constexpr int kPathSamples = 64;
    const SmoothPath path(orderedPoints(placed));
    grading::Path written;
    for (int i = 0; i < kPathSamples; ++i) {
        const TrajectoryPoint p = path.at(path.length() * i / (kPathSamples - 1));
        const PlanePoint font = fontUnitsOf({p.x, p.y});
        written.push_back({font.x, font.y});
    }
    const grading::QuizCheck check =
        grading::checkPathAgainstMedian(written, character, static_cast<int>(stroke));
    return std::string(grading::quizProblemId(check.problem));
}

double pressureForHalfWidth(double halfWidthUnits, const WritingSetup& setup) {
    const double radiusMm = halfWidthUnits * setup.mapping.gamma / kEmUnits;
    const double depth = depthForRadius(setup.brush, radiusMm);
    return std::clamp(depth / setup.mapping.depthPerPressure, 0.0, kMaxPressure);
}

namespace {

// The points of a model following the median (PlacementSettings::followMedian).
constexpr std::size_t kFollowPoints = 16;

// The first `fraction` of the model's path (by arc length) as `points` points, evenly spaced,
// ends kept: a prefix the writer draws as it would the model up to there. The model itself
// for the whole path at its own number of points.
std::vector<TrajectoryPoint> modelPrefix(const std::vector<TrajectoryPoint>& model, double fraction,
                                         std::size_t points) {
    if (fraction >= 1.0 && points == model.size()) {
        return model;
    }
    const SmoothPath path(model);
    std::vector<TrajectoryPoint> prefix;
    for (std::size_t i = 0; i < points; ++i) {
        prefix.push_back(path.at(std::min(fraction, 1.0) * path.length() * static_cast<double>(i) /
                                 static_cast<double>(points - 1)));
    }
    return prefix;
}

// How far the placed path lies from the median as shapes: the mean distance from each of either's
// points to the other's nearest, both ways, over the median's RMS spread.
double shapeResidual(const std::vector<PlanePoint>& drawn, const std::vector<PlanePoint>& target,
                     const SimilarityTransform& placement) {
    std::vector<PlanePoint> placed;
    for (const PlanePoint& p : drawn) {
        placed.push_back(placement.apply(p));
    }
    const auto meanNearest = [](const std::vector<PlanePoint>& from,
                                const std::vector<PlanePoint>& to) {
        double sum = 0;
        for (const PlanePoint& p : from) {
            const PlanePoint& q = to[nearestIndex(to, p)];
            sum += std::hypot(p.x - q.x, p.y - q.y);
        }
        return sum / static_cast<double>(from.size());
    };
    PlanePoint centre{0, 0};
    for (const PlanePoint& p : target) {
        centre.x += p.x / static_cast<double>(target.size());
        centre.y += p.y / static_cast<double>(target.size());
    }
    double spread = 0;
    for (const PlanePoint& p : target) {
        spread += (std::pow(p.x - centre.x, 2) + std::pow(p.y - centre.y, 2)) /
                  static_cast<double>(target.size());
    }
    return (meanNearest(placed, target) + meanNearest(target, placed)) /
           std::max(std::sqrt(spread), 1e-9);
}

// The model's placed points moved `weight` of the way onto the median, point i of n onto the
// median's point at the same fraction i / (n − 1) of its length: the correspondence the fit
// itself uses (both resampled evenly by arc length), so the ends go to the median's ends and
// the points stay in writing order.
std::vector<PlanePoint> followMedian(const std::vector<PlanePoint>& placed,
                                     const std::vector<PlanePoint>& median, double weight) {
    if (weight <= 0 || median.empty() || placed.size() < 2) {
        return placed;
    }
    const std::vector<PlanePoint> target =
        resampleByArcLength(median, static_cast<int>(placed.size()));
    std::vector<PlanePoint> moved;
    for (std::size_t i = 0; i < placed.size(); ++i) {
        moved.push_back({placed[i].x + weight * (target[i].x - placed[i].x),
                         placed[i].y + weight * (target[i].y - placed[i].y)});
    }
    return moved;
}

PlacedTrajectory placeWhole(const std::vector<TrajectoryPoint>& model, const WidthProfile& profile,
                            const WritingSetup& setup, const PlacementSettings& settings,
                            double* shape) {
    // The model as the writer draws it: the spline through its points, not their polygon.
    const SmoothPath path(model);
    std::vector<PlanePoint> drawn;
    for (int i = 0; i < settings.fitSamples; ++i) {
        const TrajectoryPoint p = path.at(path.length() * i / (settings.fitSamples - 1));
        drawn.push_back({p.x, p.y});
    }
    const std::vector<PlanePoint> target = resampleByArcLength(profile.median, settings.fitSamples);

    PlacedTrajectory placed;
    placed.placement = refineByClosestPoints(drawn, target, fitSimilarity(drawn, target),
                                             settings.closestPointIterations);
    placed.fitResidual = relativeResidual(drawn, target, placed.placement);
    *shape = shapeResidual(drawn, target, placed.placement);

    // Each placed point takes the width of the outline where the median passes nearest to it.
    std::vector<PlanePoint> corners;
    double meanPressure = 0;
    for (const TrajectoryPoint& p : model) {
        corners.push_back(placed.placement.apply({p.x, p.y}));
        meanPressure += p.pressure / static_cast<double>(model.size());
    }
    corners = followMedian(corners, profile.median, settings.followMedian);
    placed.trajectory.order = PointOrder::AsGiven;
    for (std::size_t i = 0; i < model.size(); ++i) {
        const PlanePoint& font = corners[i];
        const PlanePoint unit = characterFrameOf(font);
        const std::size_t nearest = nearestIndex(profile.median, font);
        double pressure = pressureForHalfWidth(profile.halfWidth[nearest], setup);
        if (meanPressure > 0) {
            pressure *= std::pow(model[i].pressure / meanPressure, settings.modelPressureWeight);
        }
        placed.trajectory.points.push_back({std::clamp(unit.x, 0.0, 1.0),
                                            std::clamp(unit.y, 0.0, 1.0),
                                            std::clamp(pressure, 0.0, kMaxPressure)});
    }
    return placed;
}

}  // namespace

PlacedTrajectory placeStroke(const std::vector<TrajectoryPoint>& model, const WidthProfile& profile,
                             const WritingSetup& setup, const PlacementSettings& settings) {
    if (model.size() < 2 || profile.median.empty() || settings.prefixes.empty()) {
        throw std::invalid_argument(
            "placeStroke: a model of 2 points or more, a median and a prefix to try");
    }
    // Following the median, the model is written as the spline it draws, evenly resampled:
    // enough points to take the glyph's folds where the glyph has them.
    const std::size_t points = settings.followMedian > 0
                                   ? std::max<std::size_t>(kFollowPoints, model.size())
                                   : model.size();
    PlacedTrajectory best;
    double bestShape = std::numeric_limits<double>::infinity();
    for (const double fraction : settings.prefixes) {
        double shape = 0;
        PlacedTrajectory placed =
            placeWhole(modelPrefix(model, fraction, points), profile, setup, settings, &shape);
        if (shape < bestShape) {
            bestShape = shape;
            best = std::move(placed);
            best.prefix = std::min(fraction, 1.0);
        }
    }
    return best;
}

}  // namespace calligraphy
