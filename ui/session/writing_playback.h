// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstddef>
#include <optional>

#include "core/gray_image.h"
#include "render/scene_state.h"
#include "robot/camera.h"
#include "robot/writing_motion.h"
#include "trajectory/stroke_trajectory.h"

namespace calligraphy::ui {

/// The arm writing one trajectory, one time step at a time, for the 3D arm panel: the planned
/// motion (writing_motion.h, 1 kHz), the scene at any step (the arm's pose and the ink so far)
/// and the camera's photo of the board at that step. Cheap enough for the GUI thread: planning
/// takes milliseconds; the ink is stamped (boardInkAfter, at kInkPixelsPerMm) only when the
/// step changes, and reused for the scene and the photo of the same step.
class WritingPlayback {
  public:
    WritingPlayback();

    /// Plans the motion (InputError naming the bad point, as the writers do).
    void setTrajectory(const StrokeTrajectory& trajectory);
    /// A motion planned elsewhere on its own set-up (a whole character on the character box's
    /// board: character_writer.h).
    void setMotion(const WritingSetup& setup, WritingMotion motion);
    void clear();
    bool hasMotion() const { return motion_.has_value(); }
    std::size_t steps() const { return motion_ ? motion_->steps() : 0; }
    double timeStep() const { return motion_ ? motion_->timeStep : 0.001; }
    /// The stroke phase (brush on the paper): [writeBegin, writeEnd) of the steps.
    std::size_t writeBegin() const { return motion_ ? motion_->writeBegin : 0; }
    std::size_t writeEnd() const { return motion_ ? motion_->writeEnd : 0; }

    /// The scene at `step` (clamped); with no motion, the arm at rest over clean paper.
    render::SceneState scene(std::size_t step);
    /// What the camera above the board sees at `step` (1 = white paper), 512 × 384.
    GrayImage cameraPhoto(std::size_t step);
    /// The ink over the stroke box (Eq. 15's γ × γ square) widened by `marginMm` on every
    /// side (the brush's belly reaches past the box) at `step`: 1 = ink, row 0 at the top;
    /// empty with no motion.
    GrayImage strokeBoxInk(std::size_t step, double marginMm = 0);

    static constexpr double kInkPixelsPerMm = 3;

  private:
    const GrayImage& inkAt(std::size_t step);

    WritingSetup setup_;
    Camera camera_;
    std::optional<WritingMotion> motion_;
    GrayImage ink_;
    std::optional<std::size_t> inkStep_;  ///< the step ink_ was stamped for
};

}  // namespace calligraphy::ui
