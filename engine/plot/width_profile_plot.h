// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace calligraphy {

/// A stroke's width along its length against real strokes' (learning/brushwork.h): at each
/// station (a fraction of the length, ascending in (0, 1)) the real strokes' 10–90 % band and
/// median and the learnt samples' median width, in mm. All vectors have one entry per station.
struct WidthProfilePanel {
    std::string title;  ///< ASCII (drawn with OpenCV's Hershey font)
    std::vector<double> fractions;
    std::vector<double> realLow, realMedian, realHigh, learnt;
};

/// Draws one panel: the real band (pale), the real median (dashed grey) and the learnt samples'
/// median (vermilion), x = fraction of the stroke's length from its start, y = width in mm from
/// 0. Returns the PNG bytes. InputError when the vectors differ in length or are empty.
std::vector<std::uint8_t> renderWidthProfilePlot(const WidthProfilePanel& panel);

}  // namespace calligraphy
