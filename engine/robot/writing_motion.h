// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "core/gray_image.h"
#include "robot/arm_model.h"
#include "robot/writing_setup.h"
#include "trajectory/stroke_trajectory.h"

namespace calligraphy {

/// The arm's whole movement while it writes one trajectory, one entry per time step of the
/// set-up's timing (settle, descend, write, lift; see TimedPath): what the 3D preview plays, the
/// joint-angle export lists and the machine programs follow. The joints are the closed-form
/// inverse kinematics of each commanded tip position — the kinematic writer's arm, which follows
/// its path exactly.
struct WritingMotion {
    double timeStep = 0.001;                ///< s between entries
    std::vector<Eigen::Vector3d> boardTip;  ///< commanded tip, board frame (mm; z = −depth)
    std::vector<Eigen::Vector3d> robotTip;  ///< the same points in the robot frame (mm)
    std::vector<JointVector> joints;        ///< θ1…θ4 (rad) reaching robotTip
    std::size_t writeBegin = 0;             ///< first entry of the stroke phase
    std::size_t writeEnd = 0;               ///< one past its last entry

    std::size_t steps() const { return boardTip.size(); }
    double duration() const { return timeStep * static_cast<double>(steps()); }
    /// The entry at time fraction t ∈ [0, 1] of the motion (clamped), for `--t`.
    std::size_t stepAt(double t) const;
};

/// Plans the movement for a trajectory (validated; InputError naming the bad point, or the
/// unreachable tip position, as the writers do).
WritingMotion planWritingMotion(const WritingSetup& setup, const StrokeTrajectory& trajectory);

/// The ink on the whole board after the first `steps` entries of the motion: a
/// board.width × board.height mm canvas at `pixelsPerMm` (1 = ink, 0 = bare paper; row 0 is the
/// board's far edge, y = board.height, as the board is seen from the writer's side), stamped
/// with the set-up's brush exactly as the writers stamp.
GrayImage boardInkAfter(const WritingSetup& setup, const WritingMotion& motion, std::size_t steps,
                        double pixelsPerMm);

}  // namespace calligraphy
