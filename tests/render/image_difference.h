// SPDX-License-Identifier: Apache-2.0
#pragma once

// Comparing renders with a stated tolerance (Magnum's golden-image habit).

#include <algorithm>
#include <cstdlib>

#include "core/color_image.h"

namespace calligraphy::testing {

struct ImageDifference {
    double meanLevels = 0;  ///< mean |a − b| over all channels, in 8-bit levels
    int pixelsOver = 0;     ///< pixels whose largest channel difference exceeds the threshold
};

inline ImageDifference compareImages(const ColorImage& a, const ColorImage& b, int pixelThreshold) {
    ImageDifference result;
    if (a.width != b.width || a.height != b.height) {
        result.meanLevels = 255;
        result.pixelsOver = std::max(a.width * a.height, b.width * b.height);
        return result;
    }
    double sum = 0;
    for (int y = 0; y < a.height; ++y) {
        for (int x = 0; x < a.width; ++x) {
            int largest = 0;
            for (int c = 0; c < 3; ++c) {
                const int d = std::abs(int(a.at(x, y, c)) - int(b.at(x, y, c)));
                sum += d;
                largest = std::max(largest, d);
            }
            result.pixelsOver += largest > pixelThreshold ? 1 : 0;
        }
    }
    result.meanLevels = sum / (3.0 * a.width * a.height);
    return result;
}

/// |a − b| × 4, for looking at a failure.
inline ColorImage differenceImage(const ColorImage& a, const ColorImage& b) {
    ColorImage diff(a.width, a.height);
    if (a.width != b.width || a.height != b.height) {
        return diff;
    }
    for (std::size_t i = 0; i < a.pixels.size(); ++i) {
        diff.pixels[i] = static_cast<std::uint8_t>(
            std::min(255, 4 * std::abs(int(a.pixels[i]) - int(b.pixels[i]))));
    }
    return diff;
}

}  // namespace calligraphy::testing
