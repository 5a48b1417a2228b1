// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <vector>

#include "core/gray_image.h"

namespace calligraphy {

/// One style of a stroke among a gallery's samples (the paper's Fig. 11 shows two styles of
/// one stroke).
struct StyleVariant {
    std::vector<std::size_t> members;  ///< gallery indices, nearest the centre first
    GrayImage centre;                  ///< the members' mean image
};

/// Splits equally sized images into `k` styles by k-means on their pixels (squared Euclidean
/// distance): deterministic farthest-point start (the image farthest from the mean of all,
/// then each next one farthest from the centres chosen so far), then Lloyd's iterations until
/// no image changes style (at most 100). Styles come largest first; empty ones are dropped.
/// InputError when there are fewer images than k, k < 1, or sizes differ.
std::vector<StyleVariant> findStyleVariants(const std::vector<GrayImage>& images, int k);

}  // namespace calligraphy
