// SPDX-License-Identifier: Apache-2.0
#include "robot/writing_setup.h"

#include <cmath>
#include <sstream>
#include <string>

#include "core/errors.h"

namespace calligraphy {

WritingSetup defaultWritingSetup() {
    WritingSetup setup;
    // Board x (page right) = robot −y, board y (page up) = robot x, board z = robot z.
    Eigen::Matrix3d rotation;
    rotation << 0, 1, 0, -1, 0, 0, 0, 0, 1;
    setup.board.robotFromBoard = Eigen::Isometry3d::Identity();
    setup.board.robotFromBoard.linear() = rotation;
    // The board's centre (60, 60) sits 205 mm in front of the base, on its axis.
    setup.board.robotFromBoard.translation() = Eigen::Vector3d(205 - 60, 60, 0);
    return setup;
}

Eigen::Vector3d robotPoint(const WritingSetup& setup, const Eigen::Vector3d& boardPoint) {
    return setup.board.robotFromBoard * boardPoint;
}

void checkWritingSetup(const WritingSetup& setup) {
    const StrokeToBoard& mapping = setup.mapping;
    if (!(mapping.gamma > 0) || !(mapping.depthPerPressure > 0)) {
        throw InputError(
            "writing set-up: the stroke scale γ and the depth per pressure κ must be "
            "positive");
    }
    const double fullDepth = mapping.depthPerPressure * kMaxPressure;
    if (fullDepth > setup.brush.hairLength) {
        std::ostringstream why;
        why << "writing set-up: full pressure would press the brush " << fullDepth
            << " mm deep, beyond its " << setup.brush.hairLength << " mm hairs";
        throw InputError(why.str());
    }
    const double right = mapping.originX + mapping.gamma, top = mapping.originY + mapping.gamma;
    if (mapping.originX < 0 || mapping.originY < 0 || right > setup.board.width ||
        top > setup.board.height) {
        throw InputError("writing set-up: the stroke box does not lie on the board");
    }
    constexpr int kGrid = 10;
    const double pressures[] = {0.0, kMaxPressure};
    for (int i = 0; i <= kGrid; ++i) {
        for (int j = 0; j <= kGrid; ++j) {
            const double x = static_cast<double>(i) / kGrid, y = static_cast<double>(j) / kGrid;
            for (int level = 0; level < 3; ++level) {
                Eigen::Vector3d board;
                TrajectoryPoint point{x, y, 0};
                if (level < 2) {
                    point.pressure = pressures[level];
                    board = boardPoint(mapping, point);
                } else {
                    board = boardPoint(mapping, point);
                    board.z() = setup.timing.hoverHeight;
                }
                const Eigen::Vector3d robot = robotPoint(setup, board);
                std::string reason;
                if (!tryInverseKinematics(setup.arm, robot, &reason)) {
                    std::ostringstream why;
                    why << "writing set-up: stroke point (x " << x << ", y " << y << ", "
                        << (level == 2 ? std::string("hovering")
                                       : "pressure " + std::to_string(point.pressure))
                        << ") at robot (" << robot.x() << ", " << robot.y() << ", " << robot.z()
                        << ") mm is unreachable: " << reason;
                    throw InputError(why.str());
                }
            }
        }
    }
}

BoardCanvas blankBoardCanvas(const Board& board, double pixelsPerMm) {
    BoardCanvas canvas;
    canvas.ink = GrayImage(static_cast<int>(std::lround(board.width * pixelsPerMm)),
                           static_cast<int>(std::lround(board.height * pixelsPerMm)), 0.0f);
    canvas.frame.left = 0;
    canvas.frame.top = board.height;
    canvas.frame.pixelsPerMm = pixelsPerMm;
    return canvas;
}

}  // namespace calligraphy
