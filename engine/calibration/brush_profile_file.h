// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "calibration/line_width_measurement.h"
#include "robot/brush.h"

namespace calligraphy {

/// A brush profile as `calibrate measure` saves it (BRUSH.json):
///
///     {"format": "calligraphy-brush-profile", "version": 1,
///      "law": "width_mm = 2 * k * depth_mm ^ e",
///      "k": 1.62, "e": 0.71,               ← the fit (BrushProfile), what the brush model uses
///      "rms_error_mm": 0.05,               ← of the fit against the measurements
///      "measurements": [{"depth_mm": 0.5, "width_mm": 2.1, "fitted_width_mm": 2.05}, …],
///      "source": "photo.png"}
///
/// Only format, version, k and e are read back; the rest documents how the fit was made.
struct BrushProfileRecord {
    BrushProfile profile;
    std::vector<LineWidth> measurements;
    double rmsError = 0;
    std::string source;
};

std::string brushProfileJson(const BrushProfileRecord& record);

/// InputError naming `where` and the key for anything that is not such a file, or k, e out of
/// range (brushFromProfile's check).
BrushProfile parseBrushProfileJson(const std::string& text, const std::string& where);

/// Reads BRUSH.json and builds the brush it describes over the default model (brushFromProfile).
BrushModel readBrushProfileFile(const std::filesystem::path& path);

}  // namespace calligraphy
