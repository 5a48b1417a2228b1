// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "trajectory/stroke_trajectory.h"

namespace calligraphy {

/// A learned model's mean path as a calligraphy teacher reads it: the smooth pen
/// path the arm follows, its width growing with pressure (pale), the direction of writing as
/// arrows along it, every model point numbered in writing order, the start in green and the end
/// in vermilion. Frame: the stroke frame (x right, y up), framed to the path with a margin.
/// Returns PNG bytes, `size` pixels square. InputError for fewer than two points.
std::vector<std::uint8_t> renderMeanPathPlot(const StrokeTrajectory& meanPath,
                                             const std::string& title, int size = 300);

}  // namespace calligraphy
