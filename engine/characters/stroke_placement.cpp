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
    placed.placement = fitSimilarity(drawn, target);
    placed.fitResidual = relativeResidual(drawn, target, placed.placement);

    // Where each model point lies along its own path, to read the width at the same place
    // along the median. The polygon's fractions stand in for the spline's (they differ by the
    // chord error of a few per cent).
    std::vector<PlanePoint> corners;
    double meanPressure = 0;
    for (const TrajectoryPoint& p : model) {
        corners.push_back({p.x, p.y});
        meanPressure += p.pressure / static_cast<double>(model.size());
    }
    const std::vector<double> fractions = arcLengthFractions(corners);
    placed.trajectory.order = PointOrder::AsGiven;
    for (std::size_t i = 0; i < model.size(); ++i) {
        const PlanePoint font = placed.placement.apply(corners[i]);
        const PlanePoint unit = characterFrameOf(font);
        double pressure = pressureForHalfWidth(profile.halfWidthAt(fractions[i]), setup);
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
