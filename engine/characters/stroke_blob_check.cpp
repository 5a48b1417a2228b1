// SPDX-License-Identifier: Apache-2.0
#include "characters/stroke_blob_check.h"

#include "characters/em_square.h"
#include "learning/brushwork.h"
#include "learning/stroke_priors.h"

namespace calligraphy {

bool placedStrokeIsBlob(const StrokeTrajectory& placed, const StrokeRecord& glyphStroke,
                        const WritingSetup& setup) {
    if (placed.points.size() < 2) {
        return false;
    }
    // isInkBlob adds the galleries' margins to the limits; scaled so that the margins become
    // the glyph-relative ones (stroke_blob_check.h).
    BlobLimits limits = blobLimitsOf(glyphStroke, setup.mapping.gamma / kEmUnits);
    limits.peakWidthHighMm *= kGlyphBlobPeakFactor / (1 + kBlobPeakMargin);
    limits.elongationLow *= kGlyphBlobElongationFactor / (1 - kBlobElongationMargin);
    const StrokeMotion motion = measureStrokeMotion(placed, setup);
    return isInkBlob(motion.peakWidthMm, motion.centreLineMm, limits);
}

}  // namespace calligraphy
