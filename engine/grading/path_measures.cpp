// SPDX-License-Identifier: Apache-2.0
#include "grading/path_measures.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace calligraphy::grading {

Path toPath(const std::vector<Point2>& points) {
    Path path;
    path.reserve(points.size());
    for (const Point2& point : points) {
        path.push_back({point.x, point.y});
    }
    return path;
}

double distance(const PathPoint& a, const PathPoint& b) {
    return std::hypot(a.x - b.x, a.y - b.y);
}

double pathLength(const Path& path) {
    double length = 0;
    for (std::size_t i = 1; i < path.size(); ++i) {
        length += distance(path[i - 1], path[i]);
    }
    return length;
}

Path resampleEvenly(const Path& path, int count) {
    if (path.empty() || count < 2) {
        throw std::invalid_argument("resampleEvenly: a path and at least 2 points");
    }
    const double total = pathLength(path);
    Path out;
    out.reserve(static_cast<std::size_t>(count));
    if (total <= 0) {
        out.assign(static_cast<std::size_t>(count), path.front());
        return out;
    }
    std::size_t segment = 1;
    double before = 0;  // arc length at the start of `segment`
    for (int i = 0; i < count; ++i) {
        const double target = total * i / (count - 1);
        while (segment + 1 < path.size() &&
               before + distance(path[segment - 1], path[segment]) < target) {
            before += distance(path[segment - 1], path[segment]);
            ++segment;
        }
        const PathPoint& a = path[segment - 1];
        const PathPoint& b = path[std::min(segment, path.size() - 1)];
        const double span = distance(a, b);
        const double t = span > 0 ? std::clamp((target - before) / span, 0.0, 1.0) : 0.0;
        out.push_back({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)});
    }
    out.back() = path.back();
    return out;
}

Path reversed(Path path) {
    std::reverse(path.begin(), path.end());
    return path;
}

PathPoint centroid(const Path& path) {
    PathPoint sum;
    for (const PathPoint& point : path) {
        sum.x += point.x;
        sum.y += point.y;
    }
    const double n = path.empty() ? 1.0 : static_cast<double>(path.size());
    return {sum.x / n, sum.y / n};
}

Path normalizedShape(const Path& path) {
    const PathPoint centre = centroid(path);
    double squares = 0;
    for (const PathPoint& point : path) {
        squares += (point.x - centre.x) * (point.x - centre.x) +
                   (point.y - centre.y) * (point.y - centre.y);
    }
    const double rms = path.empty() ? 0.0 : std::sqrt(squares / static_cast<double>(path.size()));
    const double scale = rms > 0 ? 1.0 / rms : 1.0;
    Path shape;
    shape.reserve(path.size());
    for (const PathPoint& point : path) {
        shape.push_back({(point.x - centre.x) * scale, (point.y - centre.y) * scale});
    }
    return shape;
}

double discreteFrechet(const Path& a, const Path& b) {
    if (a.empty() || b.empty()) {
        throw std::invalid_argument("discreteFrechet: two non-empty paths");
    }
    // One row of the coupling table at a time: row[j] is the leash for a[0..i], b[0..j].
    std::vector<double> row(b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        double diagonal = 0;  // the previous row's row[j − 1]
        for (std::size_t j = 0; j < b.size(); ++j) {
            const double d = distance(a[i], b[j]);
            const double above = row[j];
            double best = 0;
            if (i == 0 && j == 0) {
                best = d;
            } else if (i == 0) {
                best = std::max(row[j - 1], d);
            } else if (j == 0) {
                best = std::max(above, d);
            } else {
                best = std::max(std::min({above, row[j - 1], diagonal}), d);
            }
            diagonal = above;
            row[j] = best;
        }
    }
    return row.back();
}

Turning pathTurning(const Path& path) {
    Turning turning;
    double previous = 0;
    bool havePrevious = false;
    for (std::size_t i = 1; i < path.size(); ++i) {
        const double dx = path[i].x - path[i - 1].x;
        const double dy = path[i].y - path[i - 1].y;
        if (dx == 0 && dy == 0) {
            continue;
        }
        const double heading = std::atan2(dy, dx);
        if (havePrevious) {
            const double change = std::remainder(heading - previous, 2 * M_PI);
            turning.signedTotal += change;
            turning.absoluteTotal += std::abs(change);
        }
        previous = heading;
        havePrevious = true;
    }
    return turning;
}

}  // namespace calligraphy::grading
