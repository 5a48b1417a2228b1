// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "trajectory/board_mapping.h"
#include "trajectory/smooth_path.h"

namespace calligraphy {

/// How the brush moves in time.
struct Timing {
    double timeStep = 0.001;    ///< s between samples: the simulation's 1 kHz control step
    double peakSpeed = 150;     ///< mm/s, the fastest the tip moves along the stroke
    double hoverHeight = 8;     ///< mm above the paper before and after the stroke
    double settleTime = 0.02;   ///< s held at the hover point before descending
    double approachTime = 0.1;  ///< s to descend from hover onto the first point
    double liftTime = 0.1;      ///< s to lift from the last point back to hover
};

/// The brush tip's commanded position at every time step, in the board frame (mm; z = −depth
/// below the paper surface, positive while hovering). Phases: settle at the hover point above
/// the first point, descend vertically onto it (the brush's press, 起笔), follow the stroke,
/// lift vertically (收笔). Every move uses a minimum-jerk time scaling
/// s(τ) = 10τ³ − 15τ⁴ + 6τ⁵ (Flash & Hogan 1985): zero velocity and acceleration at both
/// ends, as a hand writes, and gentle on the simulated motors. The stroke itself takes
/// 1.875·L / peakSpeed (the peak of the minimum-jerk speed), at least 0.1 s; the descent and
/// the lift take their phase time, or longer where that would outrun the peak speed.
struct TimedPath {
    double timeStep = 0.001;
    std::vector<Eigen::Vector3d> board;  ///< tip targets, one per step
    std::size_t writeBegin = 0;          ///< first sample of the stroke phase (on the first point)
    std::size_t writeEnd = 0;            ///< one past its last sample (on the last point)
};

/// The timed path of a smooth stroke mapped to the board by Eq. 15. Throws InputError for a
/// non-positive time step, speed or phase time.
TimedPath timePath(const SmoothPath& path, const StrokeToBoard& mapping, const Timing& timing = {});

/// s(τ) = 10τ³ − 15τ⁴ + 6τ⁵ for τ ∈ [0, 1] (clamped outside).
double minimumJerk(double tau);

}  // namespace calligraphy
