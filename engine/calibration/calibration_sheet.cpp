// SPDX-License-Identifier: Apache-2.0
#include "calibration/calibration_sheet.h"

#include <cmath>
#include <string>

#include "core/csv_number.h"
#include "core/errors.h"
#include "trajectory/smooth_path.h"
#include "trajectory/timed_path.h"

namespace calligraphy {

namespace {
constexpr double kEdgeMarginMm = 10;
constexpr double kSideMarginMm = 20;
constexpr double kMinimumPitchMm = 8;
}  // namespace

std::vector<double> defaultCalibrationDepths() {
    return {0.5, 1, 2, 3, 4, 5};
}

CalibrationSheet calibrationSheet(const Board& board, const std::vector<double>& depths,
                                  double hairLength) {
    if (depths.empty()) {
        throw InputError("calibration sheet: no depths given");
    }
    for (double depth : depths) {
        if (!(depth > 0) || !(depth <= hairLength)) {
            throw InputError("calibration sheet: depth " + formatFixed(depth, 3) +
                             " mm is outside (0, " + formatFixed(hairLength, 1) +
                             "] (the brush's hairs)");
        }
    }
    CalibrationSheet sheet;
    sheet.depths = depths;
    sheet.left = kSideMarginMm;
    sheet.right = board.width - kSideMarginMm;
    sheet.pitch = (board.height - 2 * kEdgeMarginMm) / static_cast<double>(depths.size());
    if (sheet.pitch < kMinimumPitchMm || sheet.right - sheet.left < 20) {
        throw InputError("calibration sheet: " + std::to_string(depths.size()) +
                         " lines do not fit on the board (at least 8 mm apart)");
    }
    for (std::size_t i = 0; i < depths.size(); ++i) {
        sheet.lineY.push_back(board.height - kEdgeMarginMm -
                              sheet.pitch * (static_cast<double>(i) + 0.5));
    }
    return sheet;
}

std::vector<ToolPath> calibrationToolPaths(const WritingSetup& setup,
                                           const CalibrationSheet& sheet) {
    std::vector<ToolPath> paths;
    for (std::size_t i = 0; i < sheet.depths.size(); ++i) {
        // A two-point stroke from (0, 0) to (1, 0) at pressure 1, mapped onto the line: γ is the
        // line's length and κ its depth, so the timing is the writers' own.
        StrokeToBoard mapping;
        mapping.originX = sheet.left;
        mapping.originY = sheet.lineY[i];
        mapping.gamma = sheet.right - sheet.left;
        mapping.depthPerPressure = sheet.depths[i];
        const SmoothPath line({{0, 0, 1}, {1, 0, 1}});
        const TimedPath timed = timePath(line, mapping, setup.timing);
        ToolPath path;
        path.label = "test line " + std::to_string(i + 1) + " at depth " +
                     formatFixed(sheet.depths[i], 2) + " mm";
        path.timeStep = timed.timeStep;
        path.board = timed.board;
        paths.push_back(std::move(path));
    }
    return paths;
}

GrayImage calibrationSheetInk(const WritingSetup& setup, const CalibrationSheet& sheet,
                              double pixelsPerMm) {
    BoardCanvas canvas = blankBoardCanvas(setup.board, pixelsPerMm);
    for (const ToolPath& path : calibrationToolPaths(setup, sheet)) {
        std::vector<BrushSample> samples;
        for (const Eigen::Vector3d& tip : path.board) {
            samples.push_back({tip.x(), tip.y(), -tip.z()});
        }
        stampBrushPath(canvas.ink, canvas.frame, samples, setup.brush);
    }
    return std::move(canvas.ink);
}

}  // namespace calligraphy
