// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <Eigen/Core>

#include "trajectory/stroke_trajectory.h"

namespace calligraphy {

/// The board frame: origin at the board's lower-left corner as the writer sees the page, x to
/// the right, y up the page (away from the robot), z out of the paper; millimetres. The paper
/// surface is z = 0, so a brush tip at z = −δ is pressed δ mm into it.
///
/// Eq. 15 of the paper, written in the board frame:
///     p_x^γ = x_s + γ·p_x,   p_y^γ = y_s + γ·p_y,   p_z^γ = z_s − κ·p_z,   z_s = 0.
/// The paper scales p_z with the same γ as (x, y); with γ ≈ 60 mm that would turn a pressure of
/// 5 into a 30 cm plunge, so pressure gets its own scale κ (mm of brush depth per unit),
/// and the sign says that more pressure is deeper. With κ = 1 the paper's p_z ∈ (0, 5) is
/// literally the brush depth in mm.
struct StrokeToBoard {
    double originX = 30;          ///< x_s, mm: where the stroke box's x = 0 lies on the board
    double originY = 30;          ///< y_s, mm
    double gamma = 60;            ///< γ, mm per stroke unit: the stroke box is γ × γ mm
    double depthPerPressure = 1;  ///< κ, mm of depth per unit of pressure
};

/// Eq. 15: a stroke-frame point → the brush tip's target in the board frame (mm).
Eigen::Vector3d boardPoint(const StrokeToBoard& mapping, const TrajectoryPoint& point);

}  // namespace calligraphy
