#include "characters/stroke_placement.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "characters/em_square.h"
#include "robot/brush.h"
#include "trajectory/smooth_path.h"

namespace calligraphy {

double pressureForHalfWidth(double halfWidthUnits, const WritingSetup& setup) {
    const double radiusMm = halfWidthUnits * setup.mapping.gamma / kEmUnits;
    const double depth = depthForRadius(setup.brush, radiusMm);
    return std::clamp(depth / setup.mapping.depthPerPressure, 0.0, kMaxPressure);
}

PlacedTrajectory placeStroke(const std::vector<TrajectoryPoint>& model, const WidthProfile& profile,
                             const WritingSetup& setup, const PlacementSettings& settings) {
    if (model.size() < 2 || profile.median.empty()) {
        throw std::invalid_argument("placeStroke: a model of 2 points or more and a median");
    }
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

    // Each placed point takes the width of the outline where the median passes nearest to it.
    std::vector<PlanePoint> corners;
    double meanPressure = 0;
    for (const TrajectoryPoint& p : model) {
        corners.push_back({p.x, p.y});
        meanPressure += p.pressure / static_cast<double>(model.size());
    }
    placed.trajectory.order = PointOrder::AsGiven;
    for (std::size_t i = 0; i < model.size(); ++i) {
        const PlanePoint font = placed.placement.apply(corners[i]);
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

}  // namespace calligraphy
