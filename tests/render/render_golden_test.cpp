// SPDX-License-Identifier: Apache-2.0
// The renderer's golden image, its sensitivity, and its determinism (also across threads).
//
// Thresholds (why not zero): the golden image is rendered by Mesa's llvmpipe; another Mesa or
// LLVM version, another SIMD width, or the ASan build's differently optimised float code for the
// ink may move anti-aliased edges and the shadow's filter by a few levels. A pixel counts as
// different when a channel moves by more than 48 levels; the golden test allows 0.15 % of the
// pixels (86 of 57,600) and a mean of 0.8 levels. Lifting the ink off the paper changes ~320
// such pixels and moving the arm 60 ms along the stroke ~1,900 (measured on this machine when the
// image was made; the sensitivity tests below assert they stay above the tolerance).
//
// On failure the actual image and a ×4 difference are written to the test's working folder.
// Refresh the reference deliberately: CALLIGRAPHY_UPDATE_GOLDEN=1 ./render_golden_test.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <thread>

#include "core/atomic_file.h"
#include "core/errors.h"
#include "image_difference.h"
#include "io/color_image_file.h"
#include "render/offscreen_renderer.h"
#include "render/writing_render.h"
#include "render_fixture.h"
#include "support/test_files.h"

using namespace calligraphy;
using namespace calligraphy::render;
namespace fs = std::filesystem;
namespace ct = calligraphy::testing;

namespace {

constexpr int kPixelThreshold = 48;
constexpr double kAllowedFraction = 0.0015;
constexpr double kAllowedMean = 0.8;

const fs::path kGolden =
    fs::path(CALLIGRAPHY_SOURCE_DIR) / "tests/render/golden/hengzhegou_320x180.png";

struct Fixture {
    WritingSetup setup = defaultWritingSetup();
    WritingMotion motion = planWritingMotion(setup, ct::hengzhegouTrajectory());
    WritingRenderOptions options;
    Fixture() {
        options.width = 320;
        options.height = 180;
        // Closer than the default, so that the ink (the thing a golden image must guard) fills
        // enough pixels: the board, the brush and the forearm.
        options.view.target = {200, 0, 30};
        options.view.distance = 300;
        options.view.elevation = 48;
    }
    // Mid-stroke, past the fold: the brush pressed into the paper, half the stroke inked.
    std::size_t goldenStep() const { return motion.stepAt(0.7); }
};

bool matches(const ct::ImageDifference& d, int width, int height) {
    return d.pixelsOver <= kAllowedFraction * width * height && d.meanLevels <= kAllowedMean;
}

}  // namespace

TEST(RenderGolden, MatchesTheReferenceImage) {
    const Fixture f;
    OffscreenRenderer renderer;
    const ColorImage actual =
        renderWritingStep(renderer, f.setup, f.motion, f.goldenStep(), f.options);
    if (std::getenv("CALLIGRAPHY_UPDATE_GOLDEN") != nullptr) {
        writeColorPngFile(actual, kGolden);
        GTEST_SKIP() << "wrote " << kGolden;
    }
    const ColorImage golden = readColorImageFile(kGolden);
    const ct::ImageDifference d = ct::compareImages(actual, golden, kPixelThreshold);
    const bool ok = matches(d, golden.width, golden.height);
    if (!ok) {
        writeColorPngFile(actual, "render_golden_actual.png");
        writeColorPngFile(ct::differenceImage(actual, golden), "render_golden_difference.png");
    }
    EXPECT_TRUE(ok) << d.pixelsOver << " pixels differ by more than " << kPixelThreshold
                    << " levels, mean " << d.meanLevels << " levels ("
                    << renderer.contextDescription()
                    << "); see render_golden_actual.png and render_golden_difference.png in "
                    << fs::current_path();
}

TEST(RenderGolden, ToleranceStillCatchesVanishedInk) {
    const Fixture f;
    OffscreenRenderer renderer;
    SceneState state = writingScene(f.setup, f.motion, f.goldenStep(), f.options);
    const ColorImage inked = renderer.render(state);
    state.ink = GrayImage();
    const ColorImage clean = renderer.render(state);
    const ct::ImageDifference d = ct::compareImages(inked, clean, kPixelThreshold);
    EXPECT_FALSE(matches(d, inked.width, inked.height)) << d.pixelsOver << " pixels";
    std::cout << "vanished ink: " << d.pixelsOver << " pixels, mean " << d.meanLevels << "\n";
}

TEST(RenderGolden, ToleranceStillCatchesAMovedArm) {
    const Fixture f;
    OffscreenRenderer renderer;
    SceneState state = writingScene(f.setup, f.motion, f.goldenStep(), f.options);
    const ColorImage here = renderer.render(state);
    // The same ink, the arm 60 ms (a few mm) further along the stroke.
    state.joints = f.motion.joints[f.goldenStep() + 60];
    const ColorImage there = renderer.render(state);
    const ct::ImageDifference d = ct::compareImages(here, there, kPixelThreshold);
    EXPECT_FALSE(matches(d, here.width, here.height)) << d.pixelsOver << " pixels";
    std::cout << "moved arm: " << d.pixelsOver << " pixels, mean " << d.meanLevels << "\n";
}

TEST(RenderGolden, RendersAreDeterministicAcrossRenderersAndThreads) {
    const Fixture f;
    const SceneState state = writingScene(f.setup, f.motion, f.goldenStep(), f.options);
    OffscreenRenderer renderer;
    const ColorImage first = renderer.render(state);
    EXPECT_EQ(first.pixels, renderer.render(state).pixels);
    // Two contexts on two threads at once: each its own, each the same picture.
    ColorImage a, b;
    std::thread one([&] { a = OffscreenRenderer().render(state); });
    std::thread two([&] { b = OffscreenRenderer().render(state); });
    one.join();
    two.join();
    EXPECT_EQ(first.pixels, a.pixels);
    EXPECT_EQ(first.pixels, b.pixels);
}

TEST(RenderGolden, ResizesAndRejectsBadSizes) {
    const Fixture f;
    OffscreenRenderer renderer;
    SceneState state = writingScene(f.setup, f.motion, 0, f.options);
    state.width = 64;
    state.height = 48;
    const ColorImage small = renderer.render(state);
    EXPECT_EQ(small.width, 64);
    EXPECT_EQ(small.height, 48);
    state.width = 0;
    EXPECT_THROW(renderer.render(state), InputError);
    EXPECT_GE(renderer.samples(), 1);
}

TEST(RenderLearnedStroke, ReadsTheRunAndDrawsItsMeanStroke) {
    const fs::path run = calligraphy::testing::freshFolder("render-learned") / "run";
    writeFileAtomically(run / "hengzhegou" / "model.json", ct::hengzhegouModelJson());
    WritingRenderOptions options;
    options.width = 96;
    options.height = 54;
    const Fixture f;
    OffscreenRenderer renderer;
    const ColorImage direct =
        renderWritingStep(renderer, f.setup, f.motion, f.motion.stepAt(0.5), options);
    EXPECT_EQ(renderLearnedStroke(renderer, run, StrokeClass::HengZheGou, 0.5, options).pixels,
              direct.pixels);
    EXPECT_EQ(renderLearnedStroke(run, StrokeClass::HengZheGou, 0.5, options).pixels,
              direct.pixels);
    EXPECT_THROW(renderLearnedStroke(renderer, run, StrokeClass::Heng, 0.5, options), InputError);
    fs::remove_all(run.parent_path());
}
