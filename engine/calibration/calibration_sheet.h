// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <vector>

#include "core/gray_image.h"
#include "machine/machine_program.h"
#include "robot/brush.h"
#include "robot/writing_setup.h"

namespace calligraphy {

/// depths used by default (mm): thin to full pressure at κ = 1.
std::vector<double> defaultCalibrationDepths();

/// The test-line sheet: one straight horizontal line per depth, written left to right at that
/// constant depth, from the top of the board down in the order given, evenly pitched over the
/// board less a 10 mm margin top and bottom; each from x = 20 mm to board width − 20 mm
/// (board frame), so 15+ mm of bare paper stay on either side (the measurement's paper
/// reference). The layout depends only on the board and the depths: `measure` recomputes it.
struct CalibrationSheet {
    std::vector<double> depths;  ///< mm, > 0
    std::vector<double> lineY;   ///< board y of each line (mm)
    double left = 20, right = 100;
    double pitch = 0;  ///< mm between neighbouring lines
};

/// InputError for no depth, a depth ≤ 0 or deeper than the brush's hairs, or lines closer
/// than 8 mm (too many depths for the board).
CalibrationSheet calibrationSheet(const Board& board, const std::vector<double>& depths,
                                  double hairLength = BrushModel{}.hairLength);

/// The lines as the machine writes them: hover, descend, the line, lift (TimedPath).
std::vector<ToolPath> calibrationToolPaths(const WritingSetup& setup,
                                           const CalibrationSheet& sheet);

/// The ink the brush leaves on the whole board (1 = ink; rows down the page, row 0 at board
/// y = height), stamped as the writers stamp.
GrayImage calibrationSheetInk(const WritingSetup& setup, const CalibrationSheet& sheet,
                              double pixelsPerMm);

}  // namespace calligraphy
