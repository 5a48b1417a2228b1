// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <filesystem>
#include <string>

#include "trajectory/stroke_trajectory.h"

namespace calligraphy {

/// The trajectory file format (JSON, UTF-8), read by `--batch write --trajectory FILE`:
///
///     {
///       "format": "calligraphy-trajectory",
///       "version": 1,
///       "class": "na",               // optional: the stroke class it is meant to be
///       "order": "as-given",         // optional: "sorted-xy" (the paper's, default) or "as-given"
///       "points": [[0.10, 0.80, 0.5], [0.35, 0.55, 2.0], …]   // T ≥ 2 of [x, y, pressure]
///     }
///
/// x, y in the stroke frame (see TrajectoryPoint: [0, 1], x right, y up the page), pressure in
/// [0, 5]. Unknown keys are ignored, so files can carry notes.
StrokeTrajectory parseTrajectoryJson(const std::string& text, const std::string& where = "JSON");

/// Reads and validates a trajectory file; InputError naming the path and the reason.
StrokeTrajectory readTrajectoryFile(const std::filesystem::path& path);

/// The same format, with `className` when it is not empty.
std::string trajectoryToJson(const StrokeTrajectory& trajectory, const std::string& className = "");

}  // namespace calligraphy
