// SPDX-License-Identifier: Apache-2.0
#include "dataset/gray_image_conversion.h"

#include <algorithm>
#include <cmath>

namespace calligraphy::ui {

QImage toQImage(const GrayImage& image) {
    QImage result(image.width, image.height, QImage::Format_Grayscale8);
    for (int y = 0; y < image.height; ++y) {
        uchar* row = result.scanLine(y);
        for (int x = 0; x < image.width; ++x) {
            const float value = std::clamp(image.at(x, y), 0.0f, 1.0f);
            row[x] = static_cast<uchar>(std::lround(value * 255.0f));
        }
    }
    return result;
}

QImage toQImage(const ColorImage& image) {
    return QImage(image.pixels.data(), image.width, image.height, image.width * 3,
                  QImage::Format_RGB888)
        .copy();
}

QImage enlargedPixels(const QImage& image, int factor) {
    return image.scaled(image.size() * factor, Qt::IgnoreAspectRatio, Qt::FastTransformation);
}

}  // namespace calligraphy::ui
