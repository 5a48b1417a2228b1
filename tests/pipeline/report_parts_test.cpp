// SPDX-License-Identifier: Apache-2.0
// The pieces the main job's report is made of: base64 for the embedded images, the k-means
// styles of Fig. 11, the fitness plot of Fig. 8 and the throttled progress lines.

#include <gtest/gtest.h>

#include <sstream>
#include <thread>

#include <opencv2/imgcodecs.hpp>

#include "core/errors.h"
#include "pipeline/base64.h"
#include "pipeline/progress_reporter.h"
#include "pipeline/style_variants.h"
#include "plot/fitness_plot.h"

using namespace calligraphy;

namespace {

std::vector<std::uint8_t> bytes(const std::string& text) {
    return {text.begin(), text.end()};
}

// A 28×28 image with a horizontal (or vertical) bar, shifted by `offset` pixels.
GrayImage bar(bool horizontal, int offset) {
    GrayImage image(28, 28, 0.0f);
    for (int a = 4; a < 24; ++a) {
        for (int b = 12 + offset; b < 16 + offset; ++b) {
            (horizontal ? image.at(a, b) : image.at(b, a)) = 1.0f;
        }
    }
    return image;
}

}  // namespace

TEST(Base64, MatchesTheRfc4648TestVectors) {
    EXPECT_EQ(base64Encode(bytes("")), "");
    EXPECT_EQ(base64Encode(bytes("f")), "Zg==");
    EXPECT_EQ(base64Encode(bytes("fo")), "Zm8=");
    EXPECT_EQ(base64Encode(bytes("foo")), "Zm9v");
    EXPECT_EQ(base64Encode(bytes("foob")), "Zm9vYg==");
    EXPECT_EQ(base64Encode(bytes("fooba")), "Zm9vYmE=");
    EXPECT_EQ(base64Encode(bytes("foobar")), "Zm9vYmFy");
    EXPECT_EQ(base64Encode({0xff, 0xfe, 0x00}), "//4A");
}

TEST(StyleVariants, SeparatesTwoShapesAndIsDeterministic) {
    std::vector<GrayImage> images;
    for (int i = 0; i < 12; ++i) {
        images.push_back(bar(i % 3 != 0, i % 2));  // 8 horizontal, 4 vertical, interleaved
    }
    const std::vector<StyleVariant> styles = findStyleVariants(images, 2);
    ASSERT_EQ(styles.size(), 2u);
    EXPECT_EQ(styles[0].members.size(), 8u);  // largest first
    EXPECT_EQ(styles[1].members.size(), 4u);
    for (const std::size_t i : styles[1].members) {
        EXPECT_EQ(i % 3, 0u);
    }
    EXPECT_EQ(styles[0].centre.width, 28);
    const std::vector<StyleVariant> again = findStyleVariants(images, 2);
    EXPECT_EQ(again[0].members, styles[0].members);
    EXPECT_THROW(findStyleVariants({bar(true, 0)}, 2), InputError);
}

TEST(FitnessPlot, DrawsAPngOfTheGridSizeAndRefusesRaggedCurves) {
    FitnessCurvePanel panel;
    panel.title = "heng";
    for (int g = 0; g < 50; ++g) {
        panel.mean.push_back(0.5 + g * 0.008);
        panel.min.push_back(0.3 + g * 0.008);
        panel.max.push_back(0.6 + g * 0.007);
        panel.best.push_back(0.62 + g * 0.007);
    }
    const std::vector<std::uint8_t> png = renderFitnessPlots({panel, panel, panel, panel}, 3, "t");
    const cv::Mat image = cv::imdecode(png, cv::IMREAD_COLOR);
    ASSERT_FALSE(image.empty());
    EXPECT_EQ(image.cols, 3 * 460);
    EXPECT_EQ(image.rows, 44 + 2 * 350);
    panel.best.pop_back();
    EXPECT_THROW(renderFitnessPlots({panel}, 1, "t"), InputError);
}

TEST(ProgressReporter, ThrottlesUpdatesButNotStepsOrForcedLines) {
    std::ostringstream out;
    ProgressReporter progress(out, std::chrono::milliseconds(200));
    progress.beginStep(4, 7, "learning", "9 classes", 100);
    for (int i = 1; i <= 50; ++i) {
        progress.update(i, "generation " + std::to_string(i));
    }
    progress.update(51, "forced", true);
    std::this_thread::sleep_for(std::chrono::milliseconds(250));
    progress.update(60, "after the interval");
    const std::string text = out.str();
    EXPECT_NE(text.find("run: step 4/7 learning: 9 classes"), std::string::npos);
    EXPECT_NE(text.find("generation 1 "), std::string::npos);
    EXPECT_EQ(text.find("generation 2 "), std::string::npos);  // within the interval
    EXPECT_NE(text.find("forced"), std::string::npos);
    EXPECT_NE(text.find("after the interval"), std::string::npos);
    EXPECT_NE(text.find("step ETA"), std::string::npos);
    EXPECT_EQ(ProgressReporter::formatDuration(65), "1m05s");
    EXPECT_EQ(ProgressReporter::formatDuration(3725), "1h02m");
}
