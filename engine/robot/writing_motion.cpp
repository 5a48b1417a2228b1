// SPDX-License-Identifier: Apache-2.0
#include "robot/writing_motion.h"

#include <algorithm>
#include <cmath>

#include "robot/brush.h"
#include "trajectory/smooth_path.h"
#include "trajectory/timed_path.h"

namespace calligraphy {

std::size_t WritingMotion::stepAt(double t) const {
    if (boardTip.empty()) {
        return 0;
    }
    const double clamped = std::clamp(t, 0.0, 1.0);
    return static_cast<std::size_t>(std::lround(clamped * static_cast<double>(steps() - 1)));
}

WritingMotion planWritingMotion(const WritingSetup& setup, const StrokeTrajectory& trajectory) {
    validateTrajectory(trajectory);
    const SmoothPath path(orderedPoints(trajectory));
    const TimedPath timed = timePath(path, setup.mapping, setup.timing);
    WritingMotion motion;
    motion.timeStep = timed.timeStep;
    motion.writeBegin = timed.writeBegin;
    motion.writeEnd = timed.writeEnd;
    motion.boardTip = timed.board;
    motion.robotTip.reserve(timed.board.size());
    motion.joints.reserve(timed.board.size());
    for (const Eigen::Vector3d& board : timed.board) {
        const Eigen::Vector3d robot = robotPoint(setup, board);
        motion.robotTip.push_back(robot);
        motion.joints.push_back(inverseKinematics(setup.arm, robot));
    }
    return motion;
}

GrayImage boardInkAfter(const WritingSetup& setup, const WritingMotion& motion, std::size_t steps,
                        double pixelsPerMm) {
    BoardCanvas canvas = blankBoardCanvas(setup.board, pixelsPerMm);
    const std::size_t count = std::min(steps, motion.steps());
    std::vector<BrushSample> samples(count);
    for (std::size_t i = 0; i < count; ++i) {
        const Eigen::Vector3d& tip = motion.boardTip[i];
        samples[i] = {tip.x(), tip.y(), -tip.z()};
    }
    stampBrushPath(canvas.ink, canvas.frame, samples, setup.brush);
    return std::move(canvas.ink);
}

}  // namespace calligraphy
