// SPDX-License-Identifier: Apache-2.0
#include "calibration/brush_matching.h"

#include <algorithm>

namespace calligraphy {

StrokeTrajectory matchBrushWidth(const StrokeTrajectory& trajectory, const BrushModel& simulated,
                                 const BrushModel& real, double depthPerPressure) {
    StrokeTrajectory matched = trajectory;
    for (TrajectoryPoint& point : matched.points) {
        const double radius = footprintRadius(simulated, depthPerPressure * point.pressure);
        point.pressure =
            std::clamp(depthForRadius(real, radius) / depthPerPressure, 0.0, kMaxPressure);
    }
    return matched;
}

}  // namespace calligraphy
