// SPDX-License-Identifier: Apache-2.0
#include "strokes/dataset_limits.h"

#include <cmath>

namespace calligraphy {

namespace {

std::optional<std::string> pointsProblem(const std::vector<Point2>& points) {
    for (const Point2& point : points) {
        if (!std::isfinite(point.x) || !std::isfinite(point.y) ||
            std::abs(point.x) > kMaxDatasetCoordinate ||
            std::abs(point.y) > kMaxDatasetCoordinate) {
            return "has a point (" + std::to_string(point.x) + ", " + std::to_string(point.y) +
                   ") out of range (±100000 font units)";
        }
    }
    return std::nullopt;
}

// The shoelace area of the outline's points, each sub-path (from a move) on its own: curves'
// control points stand in for the curves, which is exact for the degenerate outlines this is
// for (every point on one line) and far above the limit for any real stroke.
double outlineArea(const OutlinePath& outline) {
    double total = 0, twice = 0;
    std::size_t at = 0, start = 0;
    const auto close = [&] {
        if (at > start) {
            const Point2& last = outline.points[at - 1];
            const Point2& first = outline.points[start];
            twice += double{last.x} * first.y - double{first.x} * last.y;
        }
        total += std::abs(twice) / 2;
        twice = 0;
    };
    for (const PathVerb verb : outline.verbs) {
        if (verb == PathVerb::MoveTo) {
            close();
            start = at;
        }
        for (int k = 0; k < pointsPerVerb(verb) && at < outline.points.size(); ++k, ++at) {
            if (at > start) {
                const Point2& a = outline.points[at - 1];
                const Point2& b = outline.points[at];
                twice += double{a.x} * b.y - double{b.x} * a.y;
            }
        }
    }
    close();
    return total;
}

}  // namespace

std::optional<StrokeProblem> strokeRecordProblem(const StrokeRecord& stroke) {
    const OutlinePath& outline = stroke.outline;
    if (outline.verbs.empty()) {
        return StrokeProblem{"outline", "is an empty path"};
    }
    if (outline.verbs.front() != PathVerb::MoveTo) {
        return StrokeProblem{"outline", "does not start with a move (M)"};
    }
    if (outline.verbs.size() > kMaxStrokePathLength) {
        return StrokeProblem{"outline", "has " + std::to_string(outline.verbs.size()) +
                                            " commands, more than " +
                                            std::to_string(kMaxStrokePathLength)};
    }
    if (auto problem = pointsProblem(outline.points)) {
        return StrokeProblem{"outline", *problem};
    }
    if (const double area = outlineArea(outline); !(area >= kMinOutlineArea)) {
        return StrokeProblem{"outline", "encloses no area (" + std::to_string(area) +
                                            " square font units): it would draw no ink"};
    }
    if (stroke.median.size() < 2) {
        return StrokeProblem{"median", "has fewer than two points"};
    }
    if (stroke.median.size() > kMaxStrokePathLength) {
        return StrokeProblem{"median", "has " + std::to_string(stroke.median.size()) +
                                           " points, more than " +
                                           std::to_string(kMaxStrokePathLength)};
    }
    if (auto problem = pointsProblem(stroke.median)) {
        return StrokeProblem{"median", *problem};
    }
    return std::nullopt;
}

}  // namespace calligraphy
