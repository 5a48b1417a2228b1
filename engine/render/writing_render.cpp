// SPDX-License-Identifier: Apache-2.0
#include "render/writing_render.h"

#include <algorithm>

#include "learning/learned_model.h"

namespace calligraphy::render {

SceneState writingScene(const WritingSetup& setup, const WritingMotion& motion, std::size_t step,
                        const WritingRenderOptions& options) {
    SceneState state;
    state.setup = setup;
    state.view = options.view;
    state.width = options.width;
    state.height = options.height;
    state.showGrid = options.showGrid;
    if (motion.steps() > 0) {
        const std::size_t at = std::min(step, motion.steps() - 1);
        state.joints = motion.joints[at];
        state.ink = boardInkAfter(setup, motion, at + 1, options.inkPixelsPerMm);
    }
    return state;
}

ColorImage renderWritingStep(OffscreenRenderer& renderer, const WritingSetup& setup,
                             const WritingMotion& motion, std::size_t step,
                             const WritingRenderOptions& options) {
    return renderer.render(writingScene(setup, motion, step, options));
}

ColorImage renderWritingMoment(const WritingSetup& setup, const StrokeTrajectory& trajectory,
                               double t, const WritingRenderOptions& options) {
    const WritingMotion motion = planWritingMotion(setup, trajectory);
    checkOrbitView(options.view);
    OffscreenRenderer renderer;
    return renderWritingStep(renderer, setup, motion, motion.stepAt(t), options);
}

ColorImage renderLearnedStroke(const std::filesystem::path& run, StrokeClass stroke, double t,
                               const WritingRenderOptions& options) {
    const LearnedModel learned = readLearnedModel(run, stroke);
    return renderWritingMoment(defaultWritingSetup(), meanTrajectory(learned), t, options);
}

ColorImage renderLearnedStroke(OffscreenRenderer& renderer, const std::filesystem::path& run,
                               StrokeClass stroke, double t, const WritingRenderOptions& options) {
    const LearnedModel learned = readLearnedModel(run, stroke);
    const WritingSetup setup = defaultWritingSetup();
    const WritingMotion motion = planWritingMotion(setup, meanTrajectory(learned));
    return renderWritingStep(renderer, setup, motion, motion.stepAt(t), options);
}

}  // namespace calligraphy::render
