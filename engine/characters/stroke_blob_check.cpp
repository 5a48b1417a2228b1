// SPDX-License-Identifier: Apache-2.0
#include "characters/stroke_blob_check.h"

#include "learning/stroke_priors.h"

namespace calligraphy {

BlobLimits StrokeBlobCheck::limitsOf(std::size_t type, double boxMm) {
    const std::lock_guard<std::mutex> lock(mutex_);
    const auto key = std::make_pair(type, boxMm);
    auto found = limits_.find(key);
    if (found == limits_.end()) {
        found =
            limits_.emplace(key, measureBlobLimits(dataset_, static_cast<StrokeClass>(type), boxMm))
                .first;
    }
    return found->second;
}

bool StrokeBlobCheck::isBlob(const StrokeTrajectory& placed, std::size_t type,
                             const WritingSetup& setup) {
    if (placed.points.size() < 2) {
        return false;
    }
    const BlobLimits limits = limitsOf(type, setup.mapping.gamma);
    const StrokeMotion motion = measureStrokeMotion(placed, setup);
    return isInkBlob(motion.peakWidthMm, motion.centreLineMm, limits);
}

}  // namespace calligraphy
