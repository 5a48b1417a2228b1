// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <vector>

#include "core/gray_image.h"

namespace calligraphy {

/// Lays equally sized images out in a grid, row by row, `columns` wide, separated by
/// `gap` pixels of `gapValue` — a contact sheet (the paper's Fig. 5/Fig. 10 layout).
/// Each image is enlarged `scale` times (nearest neighbour: every 28×28 pixel stays visible).
/// Throws InputError when the images differ in size or a parameter is not positive.
GrayImage tileImages(const std::vector<GrayImage>& images, int columns, int scale = 1, int gap = 2,
                     float gapValue = 0.25f);

}  // namespace calligraphy
