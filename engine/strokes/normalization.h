// SPDX-License-Identifier: Apache-2.0
#pragma once

#include "core/gray_image.h"

namespace calligraphy {

/// The one normalisation every scored image goes through (docs/dataset.md, "The image convention"):
/// crop to the ink, scale the longer side to `longerSide` pixels keeping the aspect ratio, centre
/// in a `frameSize`×`frameSize` frame. The paper's images are 28×28, white ink on black.
struct NormalizationSpec {
    int frameSize = 28;
    int longerSide = 24;        ///< leaves a 2-pixel margin, so a stroke never touches the edge
    float inkThreshold = 0.1f;  ///< a pixel is ink for cropping when above this
};

/// Normalises an image that is already white ink on black (values in [0, 1]).
/// Throws InputError when no pixel reaches the ink threshold (a blank image).
GrayImage normalizeInkImage(const GrayImage& ink, const NormalizationSpec& spec = {});

/// Turns any greyscale picture of a stroke (1 = white) into white ink on black: the polarity
/// is decided by the border (the background touches it), the background level is removed and
/// the contrast stretched, and specks far smaller than the stroke are dropped. Throws
/// InputError for a uniform (all-black, all-white or nearly so) image.
GrayImage inkFromPicture(const GrayImage& grey);

}  // namespace calligraphy
