// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

namespace calligraphy {

/// A point in font units of the hanzi-writer-data character box: x in [0, 1024] to the right,
/// y in [-124, 900] upwards (the box's top edge is y = 900).
struct Point2 {
    float x = 0;
    float y = 0;
};

using Polyline = std::vector<Point2>;

/// Axis-aligned bounds of some points.
struct Bounds {
    float minX = 0, minY = 0, maxX = 0, maxY = 0;
    float width() const { return maxX - minX; }
    float height() const { return maxY - minY; }
};

/// The drawing verbs of an SVG path as hanzi-writer-data uses them.
enum class PathVerb : std::uint8_t { MoveTo = 0, LineTo = 1, QuadTo = 2, CubicTo = 3, Close = 4 };

/// How many points each verb consumes (MoveTo 1, LineTo 1, QuadTo 2, CubicTo 3, Close 0).
int pointsPerVerb(PathVerb verb);

/// A resolution-independent outline: a sequence of verbs and the points they consume.
struct OutlinePath {
    std::vector<PathVerb> verbs;
    std::vector<Point2> points;

    bool operator==(const OutlinePath& other) const;
};

/// Parses the absolute-command SVG subset of hanzi-writer-data ("M x y Q x y x y L … C … Z").
/// Throws InputError naming the offending token for anything else.
OutlinePath parseSvgPath(std::string_view text);

/// Flattens an outline into closed polygons (one per sub-path). Curves are subdivided until
/// the chord deviates less than `tolerance` font units from the curve.
std::vector<Polyline> flattenOutline(const OutlinePath& outline, float tolerance = 0.5f);

Bounds boundsOf(const std::vector<Point2>& points);

/// Total length of a polyline in its own units.
double polylineLength(const Polyline& line);

}  // namespace calligraphy
