// SPDX-License-Identifier: Apache-2.0
#pragma once

#include "core/random.h"

namespace calligraphy {

/// One random variation of a real stroke, used only to bring rare classes' training sets up
/// to size (never on test strokes). The geometric part is applied to the outline itself
/// (before rasterising, so it stays resolution-independent), about the stroke's centre:
/// shear along x, then anisotropic scale, then rotation. The thickness change moves the
/// outline's edge outwards (positive) or inwards (negative) by `thickness` font units.
struct Augmentation {
    double rotationDegrees = 0;  ///< counter-clockwise, in the y-up font frame
    double scaleX = 1;
    double scaleY = 1;
    double shear = 0;      ///< x += shear * y
    double thickness = 0;  ///< font units per side

    bool isIdentity() const {
        return rotationDegrees == 0 && scaleX == 1 && scaleY == 1 && shear == 0 && thickness == 0;
    }
};

/// The documented ranges, all uniform: rotation ±8°, each scale in [0.9, 1.1], shear ±0.15,
/// thickness ±8 font units per side (strokes are 50–90 units wide, so about ±20 % width).
Augmentation drawAugmentation(Random& random);

}  // namespace calligraphy
