// SPDX-License-Identifier: Apache-2.0
// `--batch render` and `--batch export video` end to end, from a tiny run folder whose
// model.json is written directly (no learning needed).

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <opencv2/videoio.hpp>

#include "../render/render_fixture.h"
#include "core/atomic_file.h"
#include "io/color_image_file.h"
#include "render/writing_video.h"
#include "support/run_studio.h"
#include "support/test_files.h"

using calligraphy::testing::contains;
using calligraphy::testing::freshFolder;
using calligraphy::testing::quoted;
using calligraphy::testing::runStudio;
using namespace calligraphy;
namespace fs = std::filesystem;
namespace ct = calligraphy::testing;

namespace {

fs::path tinyRun(const std::string& name) {
    const fs::path run = freshFolder(name) / "run";
    writeFileAtomically(run / "hengzhegou" / "model.json", ct::hengzhegouModelJson());
    return run;
}

// The board from close by (the default view shows the whole arm; at 320 px the stroke is small).
const std::string kCloseUp = " --target 200,0,30 --distance 300 --elevation 48";

}  // namespace

TEST(BatchRender, HelpNamesTheOptions) {
    const auto help = runStudio("--batch render --help");
    EXPECT_EQ(help.status, 0);
    EXPECT_TRUE(contains(help.out, "--run RUN")) << help.out;
    EXPECT_TRUE(contains(help.out, "--azimuth")) << help.out;
    const auto video = runStudio("--batch export video --help");
    EXPECT_EQ(video.status, 0);
    EXPECT_TRUE(contains(video.out, "--fps")) << video.out;
    EXPECT_TRUE(contains(runStudio("--batch --help").out, "export video"));
}

TEST(BatchRender, AMissingRunIsAClearError) {
    const fs::path folder = freshFolder("render-missing-run");
    const auto result = runStudio("--batch render --run " + quoted(folder / "nowhere") +
                                  " --class heng --out " + quoted(folder / "a.png"));
    EXPECT_EQ(result.status, 2);
    EXPECT_TRUE(contains(result.err, "nowhere")) << result.err;
    EXPECT_TRUE(contains(result.err, "does not exist")) << result.err;
    EXPECT_FALSE(fs::exists(folder / "a.png"));
}

TEST(BatchRender, AClassWithoutAModelIsAClearError) {
    const fs::path run = tinyRun("render-missing-class");
    const auto result = runStudio("--batch render --run " + quoted(run) + " --class heng --out " +
                                  quoted(run / "a.png"));
    EXPECT_EQ(result.status, 2);
    EXPECT_TRUE(contains(result.err, "model.json")) << result.err;
    EXPECT_TRUE(contains(result.err, "learn")) << result.err;
    const auto unknown = runStudio("--batch render --run " + quoted(run) +
                                   " --class nosuch --out " + quoted(run / "a.png"));
    EXPECT_EQ(unknown.status, 2);
    EXPECT_TRUE(contains(unknown.err, "nosuch")) << unknown.err;
}

TEST(BatchRender, BadOptionsAreNamed) {
    const fs::path run = tinyRun("render-bad-options");
    const std::string base = "--batch render --run " + quoted(run) + " --class hengzhegou --out " +
                             quoted(run / "a.png");
    for (const auto& [extra, named] :
         std::vector<std::pair<std::string, std::string>>{{" --size 12x12", "--size"},
                                                          {" --size wide", "--size"},
                                                          {" --t 1.5", "--t"},
                                                          {" --frame 99999999", "--frame"},
                                                          {" --frame 3 --t 0.5", "not both"},
                                                          {" --elevation 95", "--elevation"},
                                                          {" --target 1,2", "--target"}}) {
        const auto result = runStudio(base + extra);
        EXPECT_EQ(result.status, 2) << extra;
        EXPECT_TRUE(contains(result.err, named)) << extra << ": " << result.err;
    }
}

TEST(BatchRender, RendersTheArmWritingFromARunFolder) {
    const fs::path run = tinyRun("render-real");
    // The same stroke with no pressure: the arm moves alike (it ends lifted to the same hover
    // point), but the brush never touches the paper.
    const fs::path dry = run.parent_path() / "dry";
    std::string json = ct::hengzhegouModelJson();
    for (const std::string pressure : {"1.6]", "1.3]", "2.2]", "2.0]", "1.9]", "0.4]"}) {
        json.replace(json.find(pressure), pressure.size(), "0.0]");
    }
    writeFileAtomically(dry / "hengzhegou" / "model.json", json);
    const fs::path inked = run / "inked.png", clean = run / "clean.png";
    const auto finished =
        runStudio("--batch render --run " + quoted(run) + " --class hengzhegou --size 320x180" +
                  kCloseUp + " --out " + quoted(inked));
    ASSERT_EQ(finished.status, 0) << finished.err;
    EXPECT_TRUE(contains(finished.out, "above the paper")) << finished.out;  // t = 1: lifted
    const auto unpressed =
        runStudio("--batch render --run " + quoted(dry) + " --class hengzhegou --size 320x180" +
                  kCloseUp + " --out " + quoted(clean));
    ASSERT_EQ(unpressed.status, 0) << unpressed.err;
    const ColorImage a = readColorImageFile(inked), b = readColorImageFile(clean);
    ASSERT_EQ(a.width, 320);
    ASSERT_EQ(a.height, 180);
    // The ink darkens the paper where the stroke is, and only there.
    int darker = 0, lighter = 0;
    for (int y = 0; y < a.height; ++y) {
        for (int x = 0; x < a.width; ++x) {
            const int d = int(a.at(x, y, 0)) - int(b.at(x, y, 0));
            darker += d < -60;
            lighter += d > 60;
        }
    }
    EXPECT_GT(darker, 150) << lighter;
    EXPECT_LT(lighter, 5) << darker;
}

TEST(BatchRender, VideoHasTheFramesItReports) {
    const fs::path run = tinyRun("render-video");
    const fs::path out = run / "writing.mp4";
    const auto result = runStudio("--batch export video --run " + quoted(run) +
                                  " --class hengzhegou --size 160x90 --fps 10 --speed 2 "
                                  "--hold 0.5 --out " +
                                  quoted(out));
    ASSERT_EQ(result.status, 0) << result.err;
    // "wrote FILE (MP4/avc1, N frames, …)" (std::regex trips GCC 12's -Wmaybe-uninitialized
    // under the sanitizer build, so the line is taken apart by hand).
    const std::string& said = result.out;
    const std::size_t open = said.find(" ("), comma = said.find(", ", open),
                      framesAt = said.find(" frames", comma);
    ASSERT_TRUE(said.rfind("wrote ", 0) == 0 && open != std::string::npos &&
                comma != std::string::npos && framesAt != std::string::npos)
        << said;
    const fs::path written = said.substr(6, open - 6);
    const std::string format = said.substr(open + 2, comma - open - 2);
    EXPECT_TRUE((written == out && (format == "MP4/avc1" || format == "MP4/mp4v")) ||
                (written == fs::path(out).replace_extension(".avi") && format == "AVI/MJPG"))
        << said;
    const int reported = std::stoi(said.substr(comma + 2, framesAt - comma - 2));

    render::VideoOptions options;
    options.fps = 10;
    options.speed = 2;
    options.holdSeconds = 0.5;
    const WritingMotion motion =
        planWritingMotion(defaultWritingSetup(), ct::hengzhegouTrajectory());
    const int expected = render::videoFrameCount(motion, options);
    EXPECT_EQ(reported, expected);

    cv::VideoCapture capture(written.string());
    ASSERT_TRUE(capture.isOpened()) << written;
    int frames = 0;
    cv::Mat frame;
    while (capture.read(frame)) {
        EXPECT_EQ(frame.cols, 160);
        EXPECT_EQ(frame.rows, 90);
        ++frames;
    }
    EXPECT_EQ(frames, expected);
    // No temporary file left beside it.
    for (const auto& entry : fs::directory_iterator(run)) {
        EXPECT_FALSE(contains(entry.path().filename().string(), "partial")) << entry.path();
    }
}

TEST(BatchRender, VideoRefusesOtherFormats) {
    const fs::path run = tinyRun("render-video-format");
    const auto result = runStudio("--batch export video --run " + quoted(run) +
                                  " --class hengzhegou --out " + quoted(run / "a.gif"));
    EXPECT_EQ(result.status, 2);
    EXPECT_TRUE(contains(result.err, ".mp4")) << result.err;
}
