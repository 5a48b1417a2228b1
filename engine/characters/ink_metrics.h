// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstddef>

#include "core/gray_image.h"

namespace calligraphy {

/// How two ink images of the em square agree (the written character against the glyph, or one
/// stroke against its outline). Both are thresholded at 0.5 coverage.
struct InkComparison {
    double iou = 0;             ///< |A ∩ B| / |A ∪ B|; 1 when both are empty
    double chamferUnits = 0;    ///< symmetric Chamfer distance, font units: the mean over A's ink
                                ///< pixels of the distance to B's nearest and over B's to A's,
                                ///< averaged; −1 when exactly one of them is empty
    std::size_t xorPixels = 0;  ///< pixels inked in exactly one
    std::size_t writtenPixels = 0, referencePixels = 0;
};

/// Compares `written` with `reference`, two images of the same size of the em square (1024
/// font units across); std::invalid_argument when the sizes differ.
InkComparison compareInk(const GrayImage& written, const GrayImage& reference);

}  // namespace calligraphy
