// SPDX-License-Identifier: Apache-2.0
// The 3D renderer's costs, headless (OSMesa llvmpipe, on the CPU's cores): one 1280×720 frame
// of the writing scene with 4× MSAA, including the shadow pass, the resolve and the readback
// into an RGB image (what `render` and every video frame pay); and a video frame, which also
// stamps the ink written so far. The target is under 1 s per 1280×720 frame on two cores.

#include <benchmark/benchmark.h>

#include "../render/render_fixture.h"
#include "render/offscreen_renderer.h"
#include "render/writing_render.h"

using namespace calligraphy;
using namespace calligraphy::render;

namespace {

struct Scene {
    WritingSetup setup = defaultWritingSetup();
    WritingMotion motion = planWritingMotion(setup, calligraphy::testing::hengzhegouTrajectory());
    WritingRenderOptions options;  // 1280×720, the default view
    std::size_t step() const { return motion.stepAt(0.7); }
};

void BM_RenderFrame(benchmark::State& state) {
    const Scene scene;
    OffscreenRenderer renderer;
    const SceneState frame = writingScene(scene.setup, scene.motion, scene.step(), scene.options);
    for (auto _ : state) {
        const ColorImage image = renderer.render(frame);
        benchmark::DoNotOptimize(image.pixels.data());
    }
    state.SetLabel("1280x720, " + std::to_string(renderer.samples()) + "x MSAA, " +
                   renderer.contextDescription());
}
BENCHMARK(BM_RenderFrame)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(3.0);

// A video frame: the ink of the first k steps stamped (boardInkAfter), uploaded and drawn.
void BM_RenderVideoFrame(benchmark::State& state) {
    const Scene scene;
    OffscreenRenderer renderer;
    for (auto _ : state) {
        const ColorImage image =
            renderWritingStep(renderer, scene.setup, scene.motion, scene.step(), scene.options);
        benchmark::DoNotOptimize(image.pixels.data());
    }
}
BENCHMARK(BM_RenderVideoFrame)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(3.0);

}  // namespace
