// SPDX-License-Identifier: Apache-2.0
#include "characters/character_writer.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/errors.h"
#include "robot/arm_simulation.h"
#include "robot/brush.h"
#include "trajectory/smooth_path.h"
#include "trajectory/timed_path.h"

namespace calligraphy {

namespace {

constexpr double kBoardMarginMm = 10;

// The pen-up move between two hover points, appended to `motion` (endpoints excluded). The
// points are taken by value: `from` is usually motion.boardTip.back(), which the first
// push_back may move (a reference to it would dangle: found by AddressSanitizer).
void appendTravel(const WritingSetup& setup, const Eigen::Vector3d from, const Eigen::Vector3d to,
                  WritingMotion& motion) {
    const double distance = (to - from).norm();
    const double duration =
        std::max(0.1, 1.875 * distance / setup.timing.peakSpeed);  // as timePath times a stroke
    const auto steps = static_cast<std::size_t>(std::ceil(duration / setup.timing.timeStep));
    for (std::size_t i = 1; i < steps; ++i) {
        const double s = minimumJerk(static_cast<double>(i) / static_cast<double>(steps));
        const Eigen::Vector3d board = from + s * (to - from);
        const Eigen::Vector3d robot = robotPoint(setup, board);
        motion.boardTip.push_back(board);
        motion.robotTip.push_back(robot);
        motion.joints.push_back(inverseKinematics(setup.arm, robot));
    }
}

}  // namespace

WritingSetup boardWritingSetup(double widthMm, double heightMm, double boxMm,
                               const BrushModel& brush) {
    if (!std::isfinite(boxMm) || boxMm <= 0) {
        std::ostringstream why;
        why << "character box: the size must be a positive number of mm (got " << boxMm << ")";
        throw InputError(why.str());
    }
    WritingSetup setup = defaultWritingSetup();
    setup.brush = brush;
    const Eigen::Vector3d centre =
        setup.board.robotFromBoard *
        Eigen::Vector3d(setup.board.width / 2, setup.board.height / 2, 0);
    setup.board.width = std::max(setup.board.width, widthMm + 2 * kBoardMarginMm);
    setup.board.height = std::max(setup.board.height, heightMm + 2 * kBoardMarginMm);
    // Keep the board's centre where it was: the board frame's origin moves by half the growth.
    setup.board.robotFromBoard.translation() =
        centre - setup.board.robotFromBoard.linear() *
                     Eigen::Vector3d(setup.board.width / 2, setup.board.height / 2, 0);
    setup.mapping.gamma = boxMm;
    setup.mapping.originX = (setup.board.width - boxMm) / 2;
    setup.mapping.originY = (setup.board.height - boxMm) / 2;
    return setup;
}

WritingSetup characterWritingSetup(double boxMm, const BrushModel& brush) {
    WritingSetup setup = boardWritingSetup(boxMm, boxMm, boxMm, brush);
    try {
        checkWritingSetup(setup);
    } catch (const InputError& error) {
        std::ostringstream why;
        why << "character box of " << boxMm << " mm: " << error.what()
            << " (the character box is the stroke frame here; try a smaller --size)";
        throw InputError(why.str());
    }
    return setup;
}

void appendCharacterMotion(const WritingSetup& setup, const ComposedCharacter& composed,
                           CharacterMotion& result) {
    WritingMotion& all = result.motion;
    all.timeStep = setup.timing.timeStep;
    for (const ComposedStroke& stroke : composed.strokes) {
        const WritingMotion part = planWritingMotion(setup, stroke.placed.trajectory);
        if (!all.boardTip.empty()) {
            appendTravel(setup, all.boardTip.back(), part.boardTip.front(), all);
        }
        const std::size_t begin = all.boardTip.size();
        all.boardTip.insert(all.boardTip.end(), part.boardTip.begin(), part.boardTip.end());
        all.robotTip.insert(all.robotTip.end(), part.robotTip.begin(), part.robotTip.end());
        all.joints.insert(all.joints.end(), part.joints.begin(), part.joints.end());
        result.strokes.emplace_back(begin, all.boardTip.size());
        if (result.strokes.size() == 1) {
            all.writeBegin = begin + part.writeBegin;
        }
        all.writeEnd = begin + part.writeEnd;
    }
}

CharacterMotion planCharacterMotion(const WritingSetup& setup, const ComposedCharacter& composed) {
    CharacterMotion result;
    appendCharacterMotion(setup, composed, result);
    return result;
}

CanvasFrame emSquareFrame(const WritingSetup& setup, int pixels) {
    CanvasFrame frame;
    frame.left = setup.mapping.originX;
    frame.top = setup.mapping.originY + setup.mapping.gamma;
    frame.pixelsPerMm = pixels / setup.mapping.gamma;
    return frame;
}

namespace {

GrayImage stampedTips(const WritingSetup& setup, const std::vector<Eigen::Vector3d>& tips,
                      std::size_t begin, std::size_t end, int pixels) {
    std::vector<BrushSample> samples;
    samples.reserve(end - begin);
    for (std::size_t i = begin; i < end; ++i) {
        samples.push_back({tips[i].x(), tips[i].y(), -tips[i].z()});
    }
    GrayImage ink(pixels, pixels, 0.0f);
    stampBrushPath(ink, emSquareFrame(setup, pixels), samples, setup.brush);
    return ink;
}

}  // namespace

GrayImage placedStrokeInk(const WritingSetup& setup, const StrokeTrajectory& trajectory,
                          int pixels) {
    validateTrajectory(trajectory);
    const TimedPath timed =
        timePath(SmoothPath(orderedPoints(trajectory)), setup.mapping, setup.timing);
    return stampedTips(setup, timed.board, 0, timed.board.size(), pixels);
}

WrittenCharacter writeCharacter(const WritingSetup& setup, const ComposedCharacter& composed,
                                int pixels, WriterKind writer) {
    if (pixels < 8 || pixels > 4096) {
        throw InputError("character image: " + std::to_string(pixels) + " px is outside 8–4096");
    }
    WrittenCharacter written;
    written.motion = planCharacterMotion(setup, composed);
    const WritingMotion& motion = written.motion.motion;
    // The tip as it went: the plan itself (kinematic), or the simulated arm following the
    // whole movement, travel included, so each stroke starts from where the last one left it.
    std::vector<Eigen::Vector3d> tips = motion.boardTip;
    if (writer == WriterKind::Simulated) {
        SimulationParameters physics;
        physics.timeStep = motion.timeStep;
        const SimulationRecord record = simulateArm(setup, motion.robotTip, physics);
        const Eigen::Isometry3d boardFromRobot = setup.board.robotFromBoard.inverse();
        for (std::size_t i = 0; i < tips.size(); ++i) {
            const Eigen::Vector3d board = boardFromRobot * record.tip[i];
            tips[i] = {board.x(), board.y(), -record.depth[i]};
        }
        written.tracking = record.tracking;
    }
    written.ink = GrayImage(pixels, pixels, 0.0f);
    for (const auto& [begin, end] : written.motion.strokes) {
        GrayImage ink = stampedTips(setup, tips, begin, end, pixels);
        for (std::size_t p = 0; p < ink.pixels.size(); ++p) {
            written.ink.pixels[p] = std::max(written.ink.pixels[p], ink.pixels[p]);
        }
        written.strokeInk.push_back(std::move(ink));
    }
    return written;
}

}  // namespace calligraphy
