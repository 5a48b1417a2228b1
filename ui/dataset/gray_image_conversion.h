// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <QImage>

#include "core/color_image.h"
#include "core/gray_image.h"

namespace calligraphy::ui {

/// An engine image as an 8-bit greyscale QImage, keeping the engine's polarity (1 = ink =
/// white on black), so that what the studio shows is exactly what the evaluator scores.
QImage toQImage(const GrayImage& image);

/// An engine colour image (RGB, 8 bits a channel) as a QImage of its own (a deep copy).
QImage toQImage(const ColorImage& image);

/// `image` enlarged by an integer factor with nearest-neighbour sampling: each pixel of the
/// 28×28 evaluator image stays a crisp square instead of being blurred.
QImage enlargedPixels(const QImage& image, int factor);

}  // namespace calligraphy::ui
