// SPDX-License-Identifier: Apache-2.0
#pragma once

#include "core/gray_image.h"
#include "render/orbit_view.h"
#include "robot/arm_model.h"
#include "robot/writing_setup.h"

namespace calligraphy::render {

/// Everything one frame of the 3D scene shows (the paper's Fig. 3 / Fig. 9): the arm of the
/// set-up at joint angles `joints`, the board of the set-up with the ink written so far, the
/// table, seen through an orbit camera, drawn into a `width` × `height` viewport.
struct SceneState {
    /// The arm (geometry), the brush (hair length, splay when pressed), the board (size, pose)
    /// and the stroke box (the practice grid is drawn around it).
    WritingSetup setup = defaultWritingSetup();
    /// θ1…θ4 in radians, as forwardKinematics takes them (the pose of WritingMotion::joints).
    JointVector joints = JointVector(0, 1.1, -1.9, 0.8);
    /// Ink coverage over the whole board (1 = ink), as boardInkAfter gives it: any resolution,
    /// row 0 at the board's far edge (y = board.height). Empty: clean paper.
    GrayImage ink;
    OrbitView view;
    int width = 1280;  ///< px
    int height = 720;  ///< px
    /// The red 米字格 practice grid (border, centre lines, diagonals) around the stroke box.
    bool showGrid = true;
};

}  // namespace calligraphy::render
