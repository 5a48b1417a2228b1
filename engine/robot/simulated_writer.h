// SPDX-License-Identifier: Apache-2.0
#pragma once

#include "robot/arm_simulation.h"
#include "robot/camera.h"
#include "robot/stroke_writer.h"

namespace calligraphy {

/// The full path: smooth timed path (Eq. 15, 1 kHz) → inverse kinematics → the Bullet arm
/// (simulateArm) → the simulated tip's brush footprints on a high-resolution paper canvas
/// covering the board → the camera's photo (perspective, blur, noise) → rectification with the
/// board's known corners → inkFromPicture (background removed, inverted to white on black, the
/// paper's last step in §3.4) → normalizeInkImage.
class SimulatedWriter : public StrokeWriter {
  public:
    static constexpr double kPaperPixelsPerMm = 4;      ///< paper canvas resolution
    static constexpr double kRectifiedPixelsPerMm = 3;  ///< ≈ the camera's own 2.6 px/mm

    explicit SimulatedWriter(const WritingSetup& setup, const SimulationParameters& physics = {});
    WriterKind kind() const override { return WriterKind::Simulated; }
    const WritingSetup& setup() const override { return setup_; }
    WrittenStroke write(const StrokeTrajectory& trajectory, std::uint64_t seed) const override;

    const Camera& camera() const { return camera_; }

  private:
    WritingSetup setup_;
    SimulationParameters physics_;
    Camera camera_;
};

}  // namespace calligraphy
