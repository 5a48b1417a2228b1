// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>

#include "core/errors.h"
#include "io/image_file.h"
#include "robot/kinematic_writer.h"
#include "robot/stroke_writer.h"
#include "trajectory/trajectory_json.h"

using namespace calligraphy;
namespace fs = std::filesystem;

namespace {

const char* const kFixtures[] = {"heng", "na", "shuwangou"};

StrokeTrajectory fixture(const std::string& name) {
    return readTrajectoryFile(fs::path(CALLIGRAPHY_SOURCE_DIR) / "resources/trajectories" /
                              (name + ".json"));
}

double thresholdedIou(const GrayImage& a, const GrayImage& b, float threshold = 0.5f) {
    std::size_t both = 0, either = 0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i) {
        const bool inA = a.pixels[i] > threshold, inB = b.pixels[i] > threshold;
        both += inA && inB;
        either += inA || inB;
    }
    return either == 0 ? 1.0 : static_cast<double>(both) / static_cast<double>(either);
}

// The fuzzy Jaccard index Σ min(a, b) / Σ max(a, b): the IoU of grey images, which does not
// flip a half-covered edge pixel in or out as a threshold does.
double softIou(const GrayImage& a, const GrayImage& b) {
    double both = 0, either = 0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i) {
        both += std::min(a.pixels[i], b.pixels[i]);
        either += std::max(a.pixels[i], b.pixels[i]);
    }
    return either == 0 ? 1.0 : both / either;
}

// Ink rows of the scored image that are not background (a sanity check that it is a stroke).
int inkPixels(const GrayImage& image) {
    int count = 0;
    for (float value : image.pixels) {
        count += value > 0.5f;
    }
    return count;
}

}  // namespace

TEST(StrokeWriter, BothWritersGiveTheSameStrokeForTheSameTrajectory) {
    const auto kinematic = makeStrokeWriter(WriterKind::Kinematic);
    const auto simulated = makeStrokeWriter(WriterKind::Simulated);
    for (const char* name : kFixtures) {
        const StrokeTrajectory trajectory = fixture(name);
        const WrittenStroke fast = kinematic->write(trajectory, 1);
        const WrittenStroke full = simulated->write(trajectory, 1);
        ASSERT_EQ(fast.scored.width, 28);
        ASSERT_EQ(full.scored.width, 28);
        EXPECT_GT(inkPixels(fast.scored), 40) << name;
        const double soft = softIou(fast.scored, full.scored);
        const double thresholded = thresholdedIou(fast.scored, full.scored);
        std::cout << name << ": fast vs full path, soft IoU " << soft << ", IoU at 0.5 "
                  << thresholded << "\n";
        // The full path loses a little of the edges' grey to the camera and the photo's ink
        // threshold (and the tip lags in the bends), so its grey edges differ more than its
        // silhouette does.
        EXPECT_GE(soft, 0.85) << name;
        EXPECT_GE(thresholded, 0.9) << name;
        EXPECT_FALSE(fast.tracking);
        ASSERT_TRUE(full.tracking);
        EXPECT_LT(full.tracking->rms, 1.0) << name;
    }
}

// The learner's canvas is small for speed (2×2 canvas pixels per scored pixel); the scored
// stroke must still be what a much finer canvas gives, for full and for thin (light) strokes.
TEST(StrokeWriter, TheFastCanvasGivesTheFineCanvasStroke) {
    const KinematicWriter fast(defaultWritingSetup());
    const KinematicWriter fine(defaultWritingSetup(), 8);
    for (const char* name : kFixtures) {
        for (const double pressureScale : {1.0, 0.35}) {
            StrokeTrajectory trajectory = fixture(name);
            for (TrajectoryPoint& point : trajectory.points) {
                point.pressure *= pressureScale;
            }
            const GrayImage a = fast.write(trajectory, 1).scored;
            const GrayImage b = fine.write(trajectory, 1).scored;
            double difference = 0;
            for (std::size_t i = 0; i < a.pixels.size(); ++i) {
                difference += std::abs(a.pixels[i] - b.pixels[i]);
            }
            difference /= static_cast<double>(a.pixels.size());
            const double soft = softIou(a, b);
            std::cout << name << " at pressure ×" << pressureScale
                      << ": 2×2 vs 8×8 supersampling, mean |difference| " << difference
                      << ", soft IoU " << soft << "\n";
            EXPECT_LT(difference, 0.01) << name;
            EXPECT_GT(soft, 0.95) << name;
        }
    }
    EXPECT_THROW(KinematicWriter(defaultWritingSetup(), 0), InputError);
}

TEST(StrokeWriter, SameSeedBitIdenticalResults) {
    const auto simulated = makeStrokeWriter(WriterKind::Simulated);
    const StrokeTrajectory trajectory = fixture("na");
    const WrittenStroke a = simulated->write(trajectory, 5);
    const WrittenStroke b = simulated->write(trajectory, 5);
    EXPECT_EQ(a.scored.pixels, b.scored.pixels);
    EXPECT_EQ(a.raw.pixels, b.raw.pixels);
    EXPECT_EQ(a.tracking->rms, b.tracking->rms);
    EXPECT_EQ(a.tracking->max, b.tracking->max);
    const WrittenStroke c = simulated->write(trajectory, 6);
    EXPECT_NE(a.raw.pixels, c.raw.pixels);  // the camera's noise follows the seed
    const auto kinematic = makeStrokeWriter(WriterKind::Kinematic);
    EXPECT_EQ(kinematic->write(trajectory, 1).scored.pixels,
              kinematic->write(trajectory, 2).scored.pixels);
}

TEST(StrokeWriter, TheWritingOrderMatters) {
    // 竖弯钩's vertical has two points at one x: sorted by (x, y) as the paper does, the path
    // starts half-way down, goes up to the top, turns and retraces the vertical. The silhouette
    // mostly coincides; the ink differs where the brush enters and turns back.
    StrokeTrajectory trajectory = fixture("shuwangou");
    const auto kinematic = makeStrokeWriter(WriterKind::Kinematic);
    const WrittenStroke asGiven = kinematic->write(trajectory, 1);
    trajectory.order = PointOrder::SortedXY;
    const WrittenStroke sorted = kinematic->write(trajectory, 1);
    const double soft = softIou(asGiven.scored, sorted.scored);
    double difference = 0;
    for (std::size_t i = 0; i < asGiven.scored.pixels.size(); ++i) {
        difference += std::abs(asGiven.scored.pixels[i] - sorted.scored.pixels[i]);
    }
    difference /= static_cast<double>(asGiven.scored.pixels.size());
    std::cout << "as given vs sorted: soft IoU " << soft << ", mean |difference| " << difference
              << "\n";
    EXPECT_LT(soft, 0.97);
    EXPECT_GT(difference, 0.005);  // five times what the canvas resolution changes
}

TEST(StrokeWriter, BadTrajectoriesAreClearErrors) {
    const auto kinematic = makeStrokeWriter(WriterKind::Kinematic);
    const auto simulated = makeStrokeWriter(WriterKind::Simulated);
    const StrokeTrajectory nan{{{0.1, 0.5, 1}, {std::nan(""), 0.5, 1}}};
    const StrokeTrajectory single{{{0.1, 0.5, 1}}};
    const StrokeTrajectory outside{{{0.1, 0.5, 1}, {0.5, 1.5, 1}}};
    for (const auto* writer : {kinematic.get(), simulated.get()}) {
        EXPECT_THROW(writer->write(nan, 1), InputError);
        EXPECT_THROW(writer->write(single, 1), InputError);
        EXPECT_THROW(writer->write(outside, 1), InputError);
        EXPECT_THROW(writer->write({}, 1), InputError);
    }
    EXPECT_THROW(writerKindFromName("magic"), InputError);
    EXPECT_EQ(writerKindFromName("simulated"), WriterKind::Simulated);
}

// Golden images of the full path (simulated arm → paper → camera → rectify → normalise).
// Tolerances are not zero: Bullet's single-precision dynamics and OpenCV's warps may round
// differently with other compilers and flags (the sanitizer build), which moves an anti-
// aliased edge pixel by a few grey levels, never the stroke. Refresh deliberately with
// CALLIGRAPHY_UPDATE_GOLDEN=1; on failure the actual image and the difference are written
// beside the test for inspection.
TEST(StrokeWriter, FullPathMatchesTheGoldenImages) {
    constexpr double kMeanThreshold = 0.01;  // mean |difference| over the 28×28 image
    constexpr double kMaxThreshold = 0.25;   // any one pixel
    const auto simulated = makeStrokeWriter(WriterKind::Simulated);
    const bool update = std::getenv("CALLIGRAPHY_UPDATE_GOLDEN") != nullptr;
    const fs::path folder = fs::path(CALLIGRAPHY_SOURCE_DIR) / "tests/robot/golden";
    for (const char* name : kFixtures) {
        const GrayImage actual = simulated->write(fixture(name), 1).scored;
        const fs::path golden = folder / (std::string(name) + "-simulated.png");
        if (update) {
            writePngFile(actual, golden);
            continue;
        }
        const GrayImage expected = readGrayImageFile(golden);
        ASSERT_EQ(expected.width, actual.width);
        ASSERT_EQ(expected.height, actual.height);
        double sum = 0, worst = 0;
        GrayImage difference(actual.width, actual.height);
        for (std::size_t i = 0; i < actual.pixels.size(); ++i) {
            // The golden PNG holds 8 bits: compare with the actual image quantised the same way.
            const double quantised = std::round(actual.pixels[i] * 255.0) / 255.0;
            const double delta = std::abs(quantised - expected.pixels[i]);
            difference.pixels[i] = static_cast<float>(delta);
            sum += delta;
            worst = std::max(worst, delta);
        }
        const double mean = sum / static_cast<double>(actual.pixels.size());
        if (mean > kMeanThreshold || worst > kMaxThreshold) {
            writePngFile(actual, std::string(name) + "-actual.png");
            writePngFile(difference, std::string(name) + "-difference.png");
        }
        EXPECT_LE(mean, kMeanThreshold) << name;
        EXPECT_LE(worst, kMaxThreshold) << name;
    }
}
