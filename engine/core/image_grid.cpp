// SPDX-License-Identifier: Apache-2.0
#include "core/image_grid.h"

#include <string>

#include "core/errors.h"

namespace calligraphy {

GrayImage tileImages(const std::vector<GrayImage>& images, int columns, int scale, int gap,
                     float gapValue) {
    if (columns <= 0 || scale <= 0 || gap < 0) {
        throw InputError("image grid: columns and scale must be positive, gap not negative");
    }
    if (images.empty()) {
        return GrayImage();
    }
    const int w = images.front().width, h = images.front().height;
    for (const GrayImage& image : images) {
        if (image.width != w || image.height != h) {
            throw InputError("image grid: images differ in size (" + std::to_string(w) + "×" +
                             std::to_string(h) + " and " + std::to_string(image.width) + "×" +
                             std::to_string(image.height) + ")");
        }
    }
    const int count = static_cast<int>(images.size());
    const int rows = (count + columns - 1) / columns;
    const int usedColumns = count < columns ? count : columns;
    GrayImage sheet(usedColumns * (w * scale + gap) + gap, rows * (h * scale + gap) + gap,
                    gapValue);
    for (int i = 0; i < count; ++i) {
        const int left = gap + (i % columns) * (w * scale + gap);
        const int top = gap + (i / columns) * (h * scale + gap);
        for (int y = 0; y < h * scale; ++y) {
            for (int x = 0; x < w * scale; ++x) {
                sheet.at(left + x, top + y) =
                    images[static_cast<std::size_t>(i)].at(x / scale, y / scale);
            }
        }
    }
    return sheet;
}

}  // namespace calligraphy
