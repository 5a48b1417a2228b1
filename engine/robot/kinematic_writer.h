// SPDX-License-Identifier: Apache-2.0
#pragma once

#include "robot/stroke_writer.h"

namespace calligraphy {

/// The fast writer: the brush tip follows the smooth path exactly (the set-up check guarantees
/// the inverse kinematics exists for every point, so it is not solved per sample). The brush is
/// stamped straight into the scored 28×28 frame, supersampled: the ink's extent comes from the
/// brush geometry (BrushPath::inkBounds), is framed as normalizeInkImage frames a picture, and each
/// scored pixel is the mean of k×k canvas pixels, each holding its exact covered fraction
/// (analytic anti-aliasing). So the result does not depend on a canvas resolution — the tests
/// compare k = 2 with k = 8 — and costs a 56×56 canvas. Descent and lift are vertical and add
/// nothing a stamp at the end points does not, so only the stroke phase is stamped.
class KinematicWriter : public StrokeWriter {
  public:
    /// Canvas pixels per scored pixel, each way.
    static constexpr int kDefaultSupersampling = 2;

    /// InputError for a supersampling outside 1–16.
    explicit KinematicWriter(const WritingSetup& setup, int supersampling = kDefaultSupersampling);
    WriterKind kind() const override { return WriterKind::Kinematic; }
    const WritingSetup& setup() const override { return setup_; }
    /// `raw` is the supersampled canvas (28k × 28k) the scored image is averaged from.
    WrittenStroke write(const StrokeTrajectory& trajectory, std::uint64_t seed) const override;
    WrittenStroke writeAlong(const StrokeTrajectory& trajectory, const SmoothPath& path,
                             std::uint64_t seed) const override;

  private:
    WrittenStroke writePath(const SmoothPath& path) const;

    WritingSetup setup_;
    int supersampling_;
};

}  // namespace calligraphy
