// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <string>
#include <vector>

namespace calligraphy {

/// One sampled point of a stroke's writing movement (the paper's Eq. 11: p_x, p_y, p_z).
///
/// Stroke frame: the page as a writer sees it, x to the right and y up the page (as in the
/// dataset's font units), both in [0, 1]: the stroke box, scaled by γ in Eq. 15. `pressure` is the
/// paper's p_z ∈ (0, 5); 0 is the brush just touching the paper (no ink), 5 the deepest press.
struct TrajectoryPoint {
    double x = 0;
    double y = 0;
    double pressure = 0;
};

constexpr double kMaxPressure = 5.0;

/// The order in which the arm visits the points. The paper (§3.3.1) sorts them in ascending
/// order of (p_x, p_y); its §5 names ignoring the writing order as a limitation, so the points'
/// own order is the alternative (needed for strokes that double back, such as 竖弯钩).
enum class PointOrder { SortedXY, AsGiven };

/// "sorted-xy" / "as-given" (the JSON trajectory format's names).
const char* pointOrderName(PointOrder order);
/// Throws InputError for an unknown name.
PointOrder pointOrderFromName(const std::string& name);

/// A sampled trajectory: T ≥ 2 points (T = 6 in the paper) and the order to write them in.
struct StrokeTrajectory {
    std::vector<TrajectoryPoint> points;
    PointOrder order = PointOrder::SortedXY;
};

/// Throws InputError naming the point and the reason when the trajectory cannot be written:
/// fewer than 2 points, a NaN or infinite value, x or y outside [0, 1], pressure outside
/// [0, 5], or all points at one place (an empty path).
void validateTrajectory(const StrokeTrajectory& trajectory);

/// The points in writing order: sorted by (x, y) ascending for SortedXY (stable, so equal
/// points keep their order), unchanged for AsGiven.
std::vector<TrajectoryPoint> orderedPoints(const StrokeTrajectory& trajectory);

}  // namespace calligraphy
