// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstddef>

#include "nn/im2col.h"

/// im2col and col2im with AVX-512F for the maps that fit it: an image at a time (a map at a
/// time folding back), a padded map row in two 16-lane registers and each output row picked
/// out of them by one permutation instead of an element-by-element gather. Same values, and
/// the same sums in the same order, as the portable functions (tested against the
/// definitions).
namespace calligraphy::nn::avx512 {

/// Whether this CPU runs these and `g` fits them: the map row that the kernel reaches,
/// (outWidth − 1)·stride + kernel, at most 32 floats, and an output row at most 16.
bool fits(const ConvGeometry& g);

/// im2col of one image's maps: its columns start at `cols`, kernel-offset rows `columns` apart.
void unfoldImage(const float* image, const ConvGeometry& g, float* cols, std::size_t columns);

/// col2im onto one (image, channel) map: `cols` is the channel's first kernel-offset row at
/// the image's first column, rows `columns` apart.
void foldMap(const float* cols, const ConvGeometry& g, std::size_t columns, float* map);

}  // namespace calligraphy::nn::avx512
