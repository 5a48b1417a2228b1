// SPDX-License-Identifier: Apache-2.0
#include "robot/simulated_writer.h"

#include <algorithm>
#include <cmath>

#include "core/errors.h"
#include "robot/brush.h"
#include "strokes/normalization.h"
#include "trajectory/smooth_path.h"
#include "trajectory/timed_path.h"

namespace calligraphy {

SimulatedWriter::SimulatedWriter(const WritingSetup& setup, const SimulationParameters& physics)
    : setup_(setup), physics_(physics), camera_(defaultCamera(setup.board)) {
    checkWritingSetup(setup_);
    setup_.timing.timeStep = physics_.timeStep;
}

WrittenStroke SimulatedWriter::write(const StrokeTrajectory& trajectory, std::uint64_t seed) const {
    validateTrajectory(trajectory);
    const SmoothPath path(orderedPoints(trajectory));
    const TimedPath timed = timePath(path, setup_.mapping, setup_.timing);
    std::vector<Eigen::Vector3d> commanded;
    commanded.reserve(timed.board.size());
    for (const Eigen::Vector3d& board : timed.board) {
        commanded.push_back(robotPoint(setup_, board));
    }
    const SimulationRecord record = simulateArm(setup_, commanded, physics_);

    // Where the simulated tip went, back on the board, with the depth the board collider gave.
    const Eigen::Isometry3d boardFromRobot = setup_.board.robotFromBoard.inverse();
    std::vector<BrushSample> samples(record.tip.size());
    for (std::size_t i = 0; i < record.tip.size(); ++i) {
        const Eigen::Vector3d board = boardFromRobot * record.tip[i];
        samples[i] = {board.x(), board.y(), record.depth[i]};
    }
    const Board& board = setup_.board;
    BoardCanvas canvas = blankBoardCanvas(board, kPaperPixelsPerMm);
    const BrushPath brushPath(std::move(samples), setup_.brush);
    brushPath.stamp(canvas.ink, canvas.frame);
    const GrayImage& paper = canvas.ink;

    WrittenStroke result;
    if (const InkBounds ink = brushPath.inkBounds(); !ink.empty()) {
        result.inkWidthMm = ink.width();
        result.inkHeightMm = ink.height();
    }
    result.tracking = record.tracking;
    result.raw = capturePhoto(camera_, board, paper, kPaperPixelsPerMm, seed);
    const NormalizationSpec spec;
    const bool inked = std::any_of(paper.pixels.begin(), paper.pixels.end(),
                                   [&](float value) { return value > spec.inkThreshold; });
    if (!inked) {
        result.blank = true;
        result.scored = GrayImage(spec.frameSize, spec.frameSize, 0.0f);
        return result;
    }
    const GrayImage rectified = rectifyPhoto(camera_, board, result.raw, kRectifiedPixelsPerMm);
    result.scored = normalizeInkImage(inkFromPicture(rectified), spec);
    return result;
}

}  // namespace calligraphy
