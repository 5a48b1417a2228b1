// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/gray_image.h"
#include "robot/arm_model.h"
#include "robot/brush.h"
#include "trajectory/board_mapping.h"
#include "trajectory/timed_path.h"

namespace calligraphy {

/// The writing board lying flat in front of the robot (§3.4, Fig. 3): a `width` × `height` mm
/// sheet whose board frame (see StrokeToBoard) is placed in the robot frame by `robotFromBoard`.
struct Board {
    double width = 120;   ///< mm along board x
    double height = 120;  ///< mm along board y
    double thickness = 10;
    Eigen::Isometry3d robotFromBoard = Eigen::Isometry3d::Identity();
};

/// Everything that turns a trajectory into brush tip targets for the arm: the arm, the brush,
/// the board and where it lies, Eq. 15's mapping and the timing.
///
/// Default (our choice): a 120 × 120 mm board, its surface level with the robot's base frame
/// (z_s = 0), page-up pointing away from the robot (board y = robot x) and centred on the robot's
/// forward axis, 145–265 mm in front of it; the 60 × 60 mm stroke box (γ = 60 mm) in the middle
/// of the board (x_s = y_s = 30 mm), i.e. 175–235 mm in front of the base and ±30 mm to the
/// sides; κ = 1 mm of brush depth per unit of pressure.
struct WritingSetup {
    ArmModel arm = paperArm();
    BrushModel brush;
    Board board;
    StrokeToBoard mapping;
    Timing timing;
};

WritingSetup defaultWritingSetup();

/// Bare paper covering the whole board at `pixelsPerMm`, and the frame that maps board
/// coordinates onto it (row 0 is the board's far edge, y = board.height): where the writers,
/// the preview and the calibration sheet stamp their ink.
struct BoardCanvas {
    GrayImage ink;  ///< coverage, 0 = bare paper
    CanvasFrame frame;
};
BoardCanvas blankBoardCanvas(const Board& board, double pixelsPerMm);

/// Board frame → robot frame (mm).
Eigen::Vector3d robotPoint(const WritingSetup& setup, const Eigen::Vector3d& boardPoint);

/// Refuses a set-up that cannot write every trajectory it may be given: throws InputError naming
/// the first unreachable stroke-frame point, its robot-frame position and the reason, when any
/// point of the stroke box — on an 11 × 11 grid, edges and corners included — is
/// unreachable at the paper surface, at full pressure (5) or at hover height; or when the
/// stroke box leaves the board; or when full pressure would press deeper than the hairs reach.
/// (The reachable set of this arm within its limits is not convex, so the grid is sampled
/// rather than only the corners.)
void checkWritingSetup(const WritingSetup& setup);

}  // namespace calligraphy
