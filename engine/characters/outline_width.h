// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <vector>

#include "characters/procrustes.h"
#include "strokes/stroke_dataset.h"

namespace calligraphy {

/// How wide a stroke's outline is along its median: at each of `samples` points spaced evenly by
/// arc length along the median (font units), the distance to the outline's edge — the distance
/// transform of the filled outline, at 2 font units a pixel over the stroke's own bounds — i.e.
/// the half-width of a round brush that fills the outline there.
///
/// A median's ends touch the outline's edge, where the distance falls to 0; a brush lowered
/// there still lays a belly, so each value is floored at half the profile's median value (the
/// stroke's typical half-width), which keeps the ends from vanishing without overshooting.
struct WidthProfile {
    std::vector<PlanePoint> median;  ///< the resampled median, font units
    std::vector<double> halfWidth;   ///< font units, one per median point
    double typicalHalfWidth = 0;     ///< the profile's median value before flooring
};

/// std::invalid_argument for samples < 2; a stroke without a median gets an empty profile.
WidthProfile strokeWidthProfile(const StrokeRecord& stroke, int samples = 64);

}  // namespace calligraphy
