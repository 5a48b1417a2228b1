// SPDX-License-Identifier: Apache-2.0
#pragma once

#include "core/gray_image.h"
#include "strokes/stroke_dataset.h"

namespace calligraphy {

/// The yardstick for composition: each stroke's median drawn with a round pen of one
/// width for the whole character — twice the mean of its strokes' typical half-widths
/// (WidthProfile::typicalHalfWidth), so the pen knows how heavy the glyph is but nothing of how
/// each stroke swells and tapers. In the em square at `pixels`, as glyphImage. What placed
/// models must beat to have added anything.
GrayImage roundPenImage(const CharacterRecord& character, int pixels);

}  // namespace calligraphy
