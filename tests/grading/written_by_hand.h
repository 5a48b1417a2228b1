// SPDX-License-Identifier: Apache-2.0
#pragma once

// A student's hand for the grading tests: a real median written as a person would trace it —
// irregularly spaced points, a slow tremor, the whole a little off in place, size and slant.
// Seeded, so every run sees the same strokes.

#include <cmath>
#include <random>

#include "grading/path_measures.h"
#include "strokes/outline.h"

namespace calligraphy::grading::testing {

struct Hand {
    double offset = 25;           ///< font units, each axis, at most
    double scale = 0.10;          ///< relative, at most
    double slant = 4.0;           ///< degrees, at most
    double tremorBase = 3;        ///< font units
    double tremorPerUnit = 0.03;  ///< × the median's length
};

inline Path writtenByHand(const Polyline& median, std::mt19937_64& random, const Hand& hand = {}) {
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    std::uniform_real_distribution<double> spacing(4.0, 12.0);
    std::uniform_real_distribution<double> phase(0.0, 2 * M_PI);
    const Path line = toPath(median);
    const double length = pathLength(line);
    // Points every 4–12 font units along the median (a pen sampled in time, speed varying).
    Path traced{line.front()};
    double walked = 0, next = spacing(random);
    for (std::size_t i = 1; i < line.size(); ++i) {
        const double step = distance(line[i - 1], line[i]);
        while (walked + step >= next && step > 0) {
            const double t = (next - walked) / step;
            traced.push_back({line[i - 1].x + t * (line[i].x - line[i - 1].x),
                              line[i - 1].y + t * (line[i].y - line[i - 1].y)});
            next += spacing(random);
        }
        walked += step;
    }
    traced.push_back(line.back());
    // A slow tremor: two waves along the arc length per axis.
    const double amplitude = hand.tremorBase + hand.tremorPerUnit * length;
    const double px1 = phase(random), px2 = phase(random), py1 = phase(random), py2 = phase(random);
    const double scale = 1 + hand.scale * unit(random);
    const double angle = hand.slant * M_PI / 180 * unit(random);
    const double dx = hand.offset * unit(random), dy = hand.offset * unit(random);
    const PathPoint centre = centroid(traced);
    Path written;
    double s = 0;
    for (std::size_t i = 0; i < traced.size(); ++i) {
        if (i > 0) {
            s += distance(traced[i - 1], traced[i]);
        }
        const double u = s / 150.0;
        const double tx = amplitude * 0.5 * (std::sin(u + px1) + std::sin(2.3 * u + px2));
        const double ty = amplitude * 0.5 * (std::sin(u + py1) + std::sin(2.3 * u + py2));
        const double x = traced[i].x - centre.x, y = traced[i].y - centre.y;
        written.push_back(
            {centre.x + scale * (std::cos(angle) * x - std::sin(angle) * y) + dx + tx,
             centre.y + scale * (std::sin(angle) * x + std::cos(angle) * y) + dy + ty});
    }
    return written;
}

}  // namespace calligraphy::grading::testing
