// SPDX-License-Identifier: Apache-2.0
#pragma once

// How resources/examples/yong_strokes.json is made from the dataset: each of 永's real medians
// (hanzi-writer-data, font units) traced as a pen would give it — a point every 10 font units
// by arc length (rounded to 0.1 unit), pressure rising from 0.35 to 0.6 mid-stroke and easing
// to 0.35 at the lift (0.35 + 0.25·sin(π·s), s the arc-length fraction), time at 400 font
// units a second with 0.4 s between strokes (rounded to a millisecond). example_file_test
// checks that the file is exactly this and rewrites it with CALLIGRAPHY_REFRESH_EXAMPLES=1.

#include <cmath>

#include "grading/grade_json.h"
#include "grading/path_measures.h"
#include "strokes/stroke_dataset.h"

namespace calligraphy::grading::testing {

inline double rounded(double value, double step) {
    return std::round(value / step) * step;
}

inline WrittenCharacter penStrokesAlongMedians(const CharacterRecord& character) {
    WrittenCharacter written;
    written.character = character.utf8();
    double clock = 0;
    for (const StrokeRecord& stroke : character.strokes) {
        const Path median = toPath(stroke.median);
        const double length = pathLength(median);
        const int count = std::max(2, static_cast<int>(std::lround(length / 10)) + 1);
        const Path points = resampleEvenly(median, count);
        PenStroke pen;
        for (int i = 0; i < count; ++i) {
            const double s = static_cast<double>(i) / (count - 1);
            PenPoint p;
            p.x = rounded(points[static_cast<std::size_t>(i)].x, 0.1);
            p.y = rounded(points[static_cast<std::size_t>(i)].y, 0.1);
            p.pressure = rounded(0.35 + 0.25 * std::sin(M_PI * s), 0.001);
            p.time = rounded(clock + s * length / 400, 0.001);
            pen.push_back(p);
        }
        clock += length / 400 + 0.4;
        written.strokes.push_back(pen);
    }
    return written;
}

}  // namespace calligraphy::grading::testing
