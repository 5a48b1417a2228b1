// SPDX-License-Identifier: Apache-2.0
#pragma once

#include "robot/brush.h"
#include "trajectory/stroke_trajectory.h"

namespace calligraphy {

/// The learned pressures re-expressed for a real brush: each point's pressure p becomes the
/// pressure at which the real brush's belly is as wide as the simulated brush's was at p:
///     p' = depthForRadius(real, footprintRadius(simulated, κ·p)) / κ,
/// clamped to the writable [0, 5] (a real brush too thin to reach the width at full pressure
/// writes as wide as it can). So a program written with a calibrated profile lays down the
/// widths the learner saw, not the depths.
StrokeTrajectory matchBrushWidth(const StrokeTrajectory& trajectory, const BrushModel& simulated,
                                 const BrushModel& real, double depthPerPressure);

}  // namespace calligraphy
