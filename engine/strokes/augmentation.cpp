// SPDX-License-Identifier: Apache-2.0
#include "strokes/augmentation.h"

namespace calligraphy {

namespace {
constexpr double kMaxRotationDegrees = 8;
constexpr double kMaxScaleChange = 0.1;
constexpr double kMaxShear = 0.15;
constexpr double kMaxThicknessUnits = 8;
}  // namespace

Augmentation drawAugmentation(Random& random) {
    Augmentation augmentation;
    // Drawn in a fixed order: the order is part of what a seed reproduces.
    augmentation.rotationDegrees = random.uniform(-kMaxRotationDegrees, kMaxRotationDegrees);
    augmentation.scaleX = random.uniform(1 - kMaxScaleChange, 1 + kMaxScaleChange);
    augmentation.scaleY = random.uniform(1 - kMaxScaleChange, 1 + kMaxScaleChange);
    augmentation.shear = random.uniform(-kMaxShear, kMaxShear);
    augmentation.thickness = random.uniform(-kMaxThicknessUnits, kMaxThicknessUnits);
    return augmentation;
}

}  // namespace calligraphy
