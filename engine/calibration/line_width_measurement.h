// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <string>
#include <vector>

#include "calibration/calibration_sheet.h"
#include "core/gray_image.h"
#include "robot/brush.h"
#include "robot/camera.h"

namespace calligraphy {

/// One test line as measured.
struct LineWidth {
    double depth = 0;  ///< mm, as written
    double width = 0;  ///< mm, measured
};

/// Measures each line's width in a photo of the sheet taken by the studio's camera
/// (camera.h): the photo is rectified to the board at 8 px/mm (rectifyPhoto, the board's known
/// corners); the paper's brightness is the median of the bare margins left and right of the
/// lines, the ink's the darkest row of the lines' cores. Across each line's band (± half the
/// pitch) and over the middle 40 % of its length (clear of the press and the lift), the width
/// is the integral of ink coverage, (paper − brightness)/(paper − ink), over the band: blur
/// and the camera's resampling move ink around but keep its integral, so no threshold biases
/// the width. InputError when the photo shows no contrast; when it looks upside down (its
/// lines are not where the sheet puts them, and are once it is turned by 180°); when it shows
/// another number of lines than the sheet's depths (both counts named); when a line is
/// missing (narrower than 0.2 mm), away from its place or reaching into its neighbour's band;
/// and when the lines grow thinner with every deeper depth (a sheet turned round on the board).
std::vector<LineWidth> measureLineWidths(const Camera& camera, const Board& board,
                                         const GrayImage& photo, const CalibrationSheet& sheet);

/// width = 2·k·δ^e fitted by least squares on log width against log depth (each line one
/// equation; the law is a power law, so the logs make it linear and weigh thin and thick
/// lines by their relative error). InputError for fewer than two lines or a single depth.
BrushProfile fitBrushProfile(const std::vector<LineWidth>& widths);

/// RMS difference (mm) between the measured widths and the profile's 2·k·δ^e.
double profileRmsError(const BrushProfile& profile, const std::vector<LineWidth>& widths);

}  // namespace calligraphy
