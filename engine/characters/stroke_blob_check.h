// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstddef>
#include <map>
#include <mutex>
#include <utility>

#include "learning/brushwork.h"
#include "robot/stroke_writer.h"
#include "strokes/stroke_dataset.h"
#include "trajectory/stroke_trajectory.h"

namespace calligraphy {

/// The blob check of the galleries (learning/brushwork.h: isInkBlob) for the strokes of written
/// characters: a stroke's widest place and the centre line it inks, as the arm writes it in the
/// character box, against the real strokes of its type at that box's scale (the 1024-unit em
/// square as the box). The limits of a type are measured the first time one of its strokes is
/// checked, once for every thread.
class StrokeBlobCheck {
  public:
    explicit StrokeBlobCheck(const StrokeDataset& dataset) : dataset_(dataset) {}

    /// Whether `placed` (character frame) of type `type` (into strokeTypeTable()) is a blob
    /// when `setup` writes it. False for a type whose limits cannot be measured.
    bool isBlob(const StrokeTrajectory& placed, std::size_t type, const WritingSetup& setup);

  private:
    BlobLimits limitsOf(std::size_t type, double boxMm);

    const StrokeDataset& dataset_;
    std::mutex mutex_;
    std::map<std::pair<std::size_t, double>, BlobLimits> limits_;
};

}  // namespace calligraphy
