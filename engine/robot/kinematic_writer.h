#pragma once

#include "robot/stroke_writer.h"

namespace calligraphy {

/// The fast writer: the brush tip follows the smooth path exactly (the set-up check guarantees
/// the inverse kinematics exists for every point, so it is not solved per sample). The brush is
/// stamped straight onto a small canvas framing the stroke — its longer side
/// `kKinematicCanvasPixels` — which is then normalised. Descent and lift are vertical and add
/// nothing a stamp at the end points does not, so only the stroke phase is stamped.
class KinematicWriter : public StrokeWriter {
  public:
    /// Longer side of the stamping canvas: 4 samples per pixel of the 24-pixel normalised
    /// stroke, enough for the analytic anti-aliasing to survive the area-averaging.
    static constexpr int kKinematicCanvasPixels = 96;

    explicit KinematicWriter(const WritingSetup& setup);
    WriterKind kind() const override { return WriterKind::Kinematic; }
    WrittenStroke write(const StrokeTrajectory& trajectory, std::uint64_t seed) const override;

  private:
    WritingSetup setup_;
};

}  // namespace calligraphy
