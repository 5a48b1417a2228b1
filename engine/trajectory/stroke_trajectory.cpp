// SPDX-License-Identifier: Apache-2.0
#include "trajectory/stroke_trajectory.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/errors.h"

namespace calligraphy {

namespace {

// Points closer than this (in stroke units, i.e. 1e-6 of the stroke box) are one place.
constexpr double kSamePlace = 1e-6;

std::string describe(std::size_t index, const TrajectoryPoint& point) {
    std::ostringstream text;
    text << "trajectory point " << index + 1 << " (x " << point.x << ", y " << point.y
         << ", pressure " << point.pressure << ")";
    return text.str();
}

}  // namespace

const char* pointOrderName(PointOrder order) {
    return order == PointOrder::SortedXY ? "sorted-xy" : "as-given";
}

PointOrder pointOrderFromName(const std::string& name) {
    if (name == "sorted-xy") {
        return PointOrder::SortedXY;
    }
    if (name == "as-given") {
        return PointOrder::AsGiven;
    }
    throw InputError("unknown point order '" + name + "' (known: sorted-xy, as-given)");
}

void validateTrajectory(const StrokeTrajectory& trajectory) {
    const auto& points = trajectory.points;
    if (points.size() < 2) {
        throw InputError("trajectory has " + std::to_string(points.size()) +
                         " point(s): a stroke needs at least 2");
    }
    for (std::size_t i = 0; i < points.size(); ++i) {
        const TrajectoryPoint& point = points[i];
        if (!std::isfinite(point.x) || !std::isfinite(point.y) || !std::isfinite(point.pressure)) {
            throw InputError(describe(i, point) + " is not a finite number");
        }
        if (point.x < 0 || point.x > 1 || point.y < 0 || point.y > 1) {
            throw InputError(describe(i, point) +
                             " is outside the stroke box: x and y must be in "
                             "[0, 1]");
        }
        if (point.pressure < 0 || point.pressure > kMaxPressure) {
            throw InputError(describe(i, point) + " has a pressure outside [0, 5]");
        }
    }
    const bool allAtOnePlace = std::all_of(points.begin(), points.end(), [&](const auto& point) {
        return std::hypot(point.x - points[0].x, point.y - points[0].y) < kSamePlace;
    });
    if (allAtOnePlace) {
        throw InputError("trajectory is an empty path: all " + std::to_string(points.size()) +
                         " points are at one place");
    }
}

std::vector<TrajectoryPoint> orderedPoints(const StrokeTrajectory& trajectory) {
    std::vector<TrajectoryPoint> points = trajectory.points;
    if (trajectory.order == PointOrder::SortedXY) {
        std::stable_sort(points.begin(), points.end(), [](const auto& a, const auto& b) {
            return a.x < b.x || (a.x == b.x && a.y < b.y);
        });
    }
    return points;
}

}  // namespace calligraphy
