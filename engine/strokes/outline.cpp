// SPDX-License-Identifier: Apache-2.0
#include "strokes/outline.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <string>

#include "core/errors.h"

namespace calligraphy {

int pointsPerVerb(PathVerb verb) {
    switch (verb) {
        case PathVerb::MoveTo:
        case PathVerb::LineTo:
            return 1;
        case PathVerb::QuadTo:
            return 2;
        case PathVerb::CubicTo:
            return 3;
        case PathVerb::Close:
            return 0;
    }
    return 0;
}

bool OutlinePath::operator==(const OutlinePath& other) const {
    if (verbs != other.verbs || points.size() != other.points.size()) {
        return false;
    }
    for (std::size_t i = 0; i < points.size(); ++i) {
        if (points[i].x != other.points[i].x || points[i].y != other.points[i].y) {
            return false;
        }
    }
    return true;
}

namespace {

std::string_view nextToken(std::string_view text, std::size_t& position) {
    while (position < text.size() && (text[position] == ' ' || text[position] == ',')) {
        ++position;
    }
    const std::size_t start = position;
    while (position < text.size() && text[position] != ' ' && text[position] != ',') {
        ++position;
    }
    return text.substr(start, position - start);
}

}  // namespace

OutlinePath parseSvgPath(std::string_view text) {
    OutlinePath path;
    std::size_t position = 0;
    for (std::string_view token = nextToken(text, position); !token.empty();
         token = nextToken(text, position)) {
        PathVerb verb;
        if (token == "M") {
            verb = PathVerb::MoveTo;
        } else if (token == "L") {
            verb = PathVerb::LineTo;
        } else if (token == "Q") {
            verb = PathVerb::QuadTo;
        } else if (token == "C") {
            verb = PathVerb::CubicTo;
        } else if (token == "Z") {
            verb = PathVerb::Close;
        } else {
            throw InputError("SVG path: unsupported command '" + std::string(token) + "'");
        }
        if (path.verbs.empty() && verb != PathVerb::MoveTo) {
            throw InputError("SVG path: must start with M, not '" + std::string(token) + "'");
        }
        path.verbs.push_back(verb);
        for (int i = 0; i < 2 * pointsPerVerb(verb); ++i) {
            const std::string_view number = nextToken(text, position);
            float value = 0;
            const auto result =
                std::from_chars(number.data(), number.data() + number.size(), value);
            if (number.empty() || result.ec != std::errc() ||
                result.ptr != number.data() + number.size() || !std::isfinite(value)) {
                throw InputError("SVG path: expected a number after '" + std::string(token) +
                                 "', found '" + std::string(number) + "'");
            }
            if (i % 2 == 0) {
                path.points.push_back({value, 0});
            } else {
                path.points.back().y = value;
            }
        }
    }
    return path;
}

namespace {

// Subdivision count for a curve whose control polygon deviates `deviation` from its chord:
// the error of n uniform segments falls as 1/n², so n = sqrt(deviation / tolerance), 1…64.
// The triangle inequality makes the deviation ≥ 0, but rounding leaves it a hair below zero
// for collinear control points: its square root was NaN, cast to int (undefined behaviour;
// fuzz_dataset_file found it). Such a curve is straight: one segment.
int segmentCount(float deviation, float tolerance) {
    if (!(deviation > 0) || !(tolerance > 0)) {
        return 1;
    }
    const float n = std::ceil(std::sqrt(deviation / tolerance));
    return n < 64 ? std::max(1, static_cast<int>(n)) : 64;
}

float distance(Point2 a, Point2 b) {
    return std::hypot(a.x - b.x, a.y - b.y);
}

}  // namespace

std::vector<Polyline> flattenOutline(const OutlinePath& outline, float tolerance) {
    std::vector<Polyline> polygons;
    std::size_t next = 0;
    Point2 current;
    for (const PathVerb verb : outline.verbs) {
        const Point2* p = outline.points.data() + next;
        next += static_cast<std::size_t>(pointsPerVerb(verb));
        switch (verb) {
            case PathVerb::MoveTo:
                polygons.push_back({p[0]});
                current = p[0];
                break;
            case PathVerb::LineTo:
                polygons.back().push_back(p[0]);
                current = p[0];
                break;
            case PathVerb::QuadTo: {
                const int n = segmentCount(
                    distance(current, p[0]) + distance(p[0], p[1]) - distance(current, p[1]),
                    tolerance);
                for (int i = 1; i <= n; ++i) {
                    const float t = static_cast<float>(i) / static_cast<float>(n), u = 1 - t;
                    polygons.back().push_back(
                        {u * u * current.x + 2 * u * t * p[0].x + t * t * p[1].x,
                         u * u * current.y + 2 * u * t * p[0].y + t * t * p[1].y});
                }
                current = p[1];
                break;
            }
            case PathVerb::CubicTo: {
                const int n = segmentCount(distance(current, p[0]) + distance(p[0], p[1]) +
                                               distance(p[1], p[2]) - distance(current, p[2]),
                                           tolerance);
                for (int i = 1; i <= n; ++i) {
                    const float t = static_cast<float>(i) / static_cast<float>(n), u = 1 - t;
                    const float a = u * u * u, b = 3 * u * u * t, c = 3 * u * t * t, d = t * t * t;
                    polygons.back().push_back(
                        {a * current.x + b * p[0].x + c * p[1].x + d * p[2].x,
                         a * current.y + b * p[0].y + c * p[1].y + d * p[2].y});
                }
                current = p[2];
                break;
            }
            case PathVerb::Close:
                break;
        }
    }
    return polygons;
}

Bounds boundsOf(const std::vector<Point2>& points) {
    Bounds bounds;
    if (points.empty()) {
        return bounds;
    }
    bounds.minX = bounds.maxX = points.front().x;
    bounds.minY = bounds.maxY = points.front().y;
    for (const Point2& point : points) {
        bounds.minX = std::min(bounds.minX, point.x);
        bounds.maxX = std::max(bounds.maxX, point.x);
        bounds.minY = std::min(bounds.minY, point.y);
        bounds.maxY = std::max(bounds.maxY, point.y);
    }
    return bounds;
}

double polylineLength(const Polyline& line) {
    double length = 0;
    for (std::size_t i = 1; i < line.size(); ++i) {
        length += std::hypot(static_cast<double>(line[i].x) - line[i - 1].x,
                             static_cast<double>(line[i].y) - line[i - 1].y);
    }
    return length;
}

}  // namespace calligraphy
