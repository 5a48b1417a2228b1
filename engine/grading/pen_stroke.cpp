// SPDX-License-Identifier: Apache-2.0
#include "grading/pen_stroke.h"

#include <algorithm>
#include <cmath>

#include "core/errors.h"
#include "grading/quiz_check.h"

namespace calligraphy::grading {

Path positionsOf(const PenStroke& stroke) {
    Path path;
    path.reserve(stroke.size());
    for (const PenPoint& point : stroke) {
        path.push_back({point.x, point.y});
    }
    return path;
}

void validatePenStroke(const PenStroke& stroke, const std::string& what) {
    validateWrittenPath(positionsOf(stroke), what);
    const bool timed = stroke.front().time.has_value();
    for (std::size_t i = 0; i < stroke.size(); ++i) {
        const PenPoint& p = stroke[i];
        const std::string where = what + ": point " + std::to_string(i + 1);
        if (!std::isfinite(p.pressure) || p.pressure < 0 || p.pressure > 1) {
            throw InputError(where + " has pressure " + std::to_string(p.pressure) +
                             "; pressure is in [0, 1]");
        }
        if (p.time.has_value() != timed) {
            throw InputError(where + ": times are given for some points and not for others");
        }
        if (p.time && !std::isfinite(*p.time)) {
            throw InputError(where + " has a NaN or infinite time");
        }
        if (p.time && i > 0 && *p.time < *stroke[i - 1].time) {
            throw InputError(where + " is earlier than the point before it (times run forwards)");
        }
    }
}

std::optional<double> strokeDuration(const PenStroke& stroke) {
    if (stroke.empty() || !stroke.front().time || !stroke.back().time) {
        return std::nullopt;
    }
    return *stroke.back().time - *stroke.front().time;
}

double meanHalfWidth(const StrokeRecord& stroke, double fallback) {
    const double length = polylineLength(stroke.median);
    if (stroke.outline.points.empty() || length <= 0) {
        return fallback;
    }
    double area = 0;
    for (const Polyline& polygon : flattenOutline(stroke.outline)) {
        for (std::size_t i = 0; i < polygon.size(); ++i) {
            const Point2& a = polygon[i];
            const Point2& b = polygon[(i + 1) % polygon.size()];
            area += static_cast<double>(a.x) * b.y - static_cast<double>(b.x) * a.y;
        }
    }
    area = std::abs(area) / 2;
    return area > 0 ? area / length / 2 : fallback;
}

PenStroke medianPenStroke(const Polyline& median, double pressure) {
    const Path path = toPath(median);
    if (path.size() < 2 || pathLength(path) <= 0) {
        return {};
    }
    const int count = std::max(2, static_cast<int>(pathLength(path) / 10) + 1);
    PenStroke pen;
    for (const PathPoint& point : resampleEvenly(path, count)) {
        pen.push_back({point.x, point.y, pressure, std::nullopt});
    }
    return pen;
}

StrokeTrajectory trajectoryOfPenStroke(const PenStroke& stroke, double halfWidthUnits,
                                       const WritingSetup& setup,
                                       const BrushworkSettings& settings) {
    // Arc length of each point, for resampling position and pressure together.
    std::vector<double> along{0};
    for (std::size_t i = 1; i < stroke.size(); ++i) {
        along.push_back(along.back() +
                        std::hypot(stroke[i].x - stroke[i - 1].x, stroke[i].y - stroke[i - 1].y));
    }
    const double total = along.back();
    const int count = std::max(2, settings.points);
    StrokeTrajectory trajectory;
    trajectory.order = PointOrder::AsGiven;
    std::size_t segment = 1;
    for (int i = 0; i < count; ++i) {
        const double s = total * i / (count - 1);
        while (segment + 1 < stroke.size() && along[segment] < s) {
            ++segment;
        }
        const PenPoint& a = stroke[segment - 1];
        const PenPoint& b = stroke[std::min(segment, stroke.size() - 1)];
        const double span = along[segment] - along[segment - 1];
        const double t = span > 0 ? std::clamp((s - along[segment - 1]) / span, 0.0, 1.0) : 0.0;
        const double x = a.x + t * (b.x - a.x), y = a.y + t * (b.y - a.y);
        const double p = a.pressure + t * (b.pressure - a.pressure);
        const double radiusMm = 2 * p * halfWidthUnits * setup.mapping.gamma / 1024.0;
        const double depth = depthForRadius(setup.brush, radiusMm);
        trajectory.points.push_back(
            {std::clamp(x / 1024.0, 0.0, 1.0), std::clamp((y + 124.0) / 1024.0, 0.0, 1.0),
             std::clamp(depth / setup.mapping.depthPerPressure, 0.0, kMaxPressure)});
    }
    return trajectory;
}

}  // namespace calligraphy::grading
