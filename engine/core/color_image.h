// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace calligraphy {

/// An 8-bit RGB image, row-major, row 0 at the top (as PNG files and screens have it), three
/// bytes per pixel in R, G, B order. What the 3D renderer returns and `render` saves.
struct ColorImage {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> pixels;  ///< width * height * 3 bytes

    ColorImage() = default;
    ColorImage(int w, int h, std::uint8_t fill = 0)
        : width(w),
          height(h),
          pixels(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 3, fill) {}

    bool empty() const { return pixels.empty(); }
    std::size_t offset(int x, int y) const {
        return (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                static_cast<std::size_t>(x)) *
               3;
    }
    /// Channel c (0 = R, 1 = G, 2 = B) of pixel (x, y).
    std::uint8_t& at(int x, int y, int c) {
        return pixels[offset(x, y) + static_cast<std::size_t>(c)];
    }
    std::uint8_t at(int x, int y, int c) const {
        return pixels[offset(x, y) + static_cast<std::size_t>(c)];
    }
};

}  // namespace calligraphy
