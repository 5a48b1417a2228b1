// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstddef>
#include <vector>

namespace calligraphy {

/// A single-channel image, row-major, values in [0, 1].
/// Convention everywhere an image is scored (the paper's): 1 = ink (white), 0 = background
/// (black).
struct GrayImage {
    int width = 0;
    int height = 0;
    std::vector<float> pixels;  ///< width * height values, row by row

    GrayImage() = default;
    GrayImage(int w, int h, float fill = 0.0f)
        : width(w),
          height(h),
          pixels(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), fill) {}

    bool empty() const { return pixels.empty(); }
    float& at(int x, int y) { return pixels[static_cast<std::size_t>(y) * width + x]; }
    float at(int x, int y) const { return pixels[static_cast<std::size_t>(y) * width + x]; }
};

}  // namespace calligraphy
