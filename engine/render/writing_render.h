// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstddef>
#include <filesystem>

#include "core/color_image.h"
#include "render/offscreen_renderer.h"
#include "render/orbit_view.h"
#include "render/scene_state.h"
#include "robot/writing_motion.h"
#include "robot/writing_setup.h"
#include "strokes/stroke_class.h"
#include "trajectory/stroke_trajectory.h"

namespace calligraphy::render {

/// How a moment of writing is shown.
struct WritingRenderOptions {
    int width = 1280;  ///< px
    int height = 720;  ///< px
    OrbitView view = defaultOrbitView();
    /// Resolution of the ink texture on the 120 mm board (4 px/mm: 480 × 480, finer than
    /// the board ever appears on screen at 1280×720).
    double inkPixelsPerMm = 4;
    bool showGrid = true;  ///< the 米字格 practice grid round the stroke box
};

/// The scene at entry `step` of the motion (clamped to its last): the arm at joints[step],
/// the ink of the first step + 1 entries on the board.
SceneState writingScene(const WritingSetup& setup, const WritingMotion& motion, std::size_t step,
                        const WritingRenderOptions& options = {});

/// The default moment of `render`: t = 1, the end of the motion — the whole stroke on the
/// paper and the brush lifted just above its last point.
constexpr double kDefaultRenderMoment = 1.0;

/// One call for the pipeline and `render`: plans the writing motion of `trajectory`
/// (InputError as planWritingMotion), and renders the moment t ∈ [0, 1] of it
/// (WritingMotion::stepAt) with a fresh headless context. Safe to call from any thread (each
/// call has its own context). A frame costs ~0.75 s at 1280×720 on the shared two-core machine
/// (BM_RenderFrame), plus the context's creation and shader compilation.
ColorImage renderWritingMoment(const WritingSetup& setup, const StrokeTrajectory& trajectory,
                               double t = kDefaultRenderMoment,
                               const WritingRenderOptions& options = {});

/// The same at entry `step` of an already planned motion, with a renderer kept across calls.
ColorImage renderWritingStep(OffscreenRenderer& renderer, const WritingSetup& setup,
                             const WritingMotion& motion, std::size_t step,
                             const WritingRenderOptions& options = {});

/// A run's learned stroke: RUN/<class>/model.json (readLearnedModel: InputError when the run,
/// the class's model or the file is bad), its mean trajectory written with the default
/// set-up, at moment t.
ColorImage renderLearnedStroke(const std::filesystem::path& run, StrokeClass stroke,
                               double t = kDefaultRenderMoment,
                               const WritingRenderOptions& options = {});

/// The same with a renderer kept across calls (one context and one shader compilation for
/// all the classes of a run instead of one each).
ColorImage renderLearnedStroke(OffscreenRenderer& renderer, const std::filesystem::path& run,
                               StrokeClass stroke, double t = kDefaultRenderMoment,
                               const WritingRenderOptions& options = {});

}  // namespace calligraphy::render
