// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <vector>

#include "strokes/outline.h"

namespace calligraphy::grading {

/// A point of the plane in double precision, font units (the 1024 em box, y up).
struct PathPoint {
    double x = 0;
    double y = 0;
};

using Path = std::vector<PathPoint>;

Path toPath(const std::vector<Point2>& points);

/// Total length of a path (its own units).
double pathLength(const Path& path);

/// `count` ≥ 2 points spaced evenly by arc length, both ends kept. A path of zero length gives
/// `count` copies of its first point. std::invalid_argument for an empty path or count < 2.
Path resampleEvenly(const Path& path, int count);

/// The path backwards (last point first).
Path reversed(Path path);

/// The mean of the points.
PathPoint centroid(const Path& path);

/// The path moved to its centroid and divided by its RMS distance from it (a path whose points
/// all coincide is only moved): its shape, whatever its position and size.
Path normalizedShape(const Path& path);

/// The discrete Fréchet distance (Eiter & Mannila 1994): the shortest leash that lets one walker
/// on each path go from its first to its last point, neither stepping back. It respects the
/// order of the points, so a path and its reverse are far apart unless the path is symmetric.
/// O(n·m) time, O(m) memory. std::invalid_argument for an empty path.
double discreteFrechet(const Path& a, const Path& b);

/// Turning along a path (radians): `signedTotal` sums the heading changes with their sign
/// (counter-clockwise positive; a full loop adds ±2π), `absoluteTotal` sums their magnitudes
/// (each reversal of a zigzag adds about π). Measured on the path as given: resample it evenly
/// first so that point spacing does not weigh in.
struct Turning {
    double signedTotal = 0;
    double absoluteTotal = 0;
};
Turning pathTurning(const Path& path);

double distance(const PathPoint& a, const PathPoint& b);

}  // namespace calligraphy::grading
