// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <filesystem>
#include <numeric>

#include "core/errors.h"
#include "robot/writing_motion.h"
#include "trajectory/trajectory_json.h"

using namespace calligraphy;
namespace fs = std::filesystem;

namespace {

StrokeTrajectory fixture(const std::string& name) {
    return readTrajectoryFile(fs::path(CALLIGRAPHY_SOURCE_DIR) / "resources/trajectories" /
                              (name + ".json"));
}

double inkSum(const GrayImage& image) {
    return std::accumulate(image.pixels.begin(), image.pixels.end(), 0.0);
}

}  // namespace

TEST(WritingMotion, JointsReachEveryCommandedTip) {
    const WritingSetup setup = defaultWritingSetup();
    const WritingMotion motion = planWritingMotion(setup, fixture("shuwangou"));
    ASSERT_GT(motion.steps(), 100u);
    ASSERT_EQ(motion.joints.size(), motion.steps());
    ASSERT_EQ(motion.robotTip.size(), motion.steps());
    EXPECT_LT(motion.writeBegin, motion.writeEnd);
    EXPECT_LE(motion.writeEnd, motion.steps());
    for (std::size_t i = 0; i < motion.steps(); i += 7) {
        EXPECT_LT((tipPosition(setup.arm, motion.joints[i]) - motion.robotTip[i]).norm(), 1e-6)
            << "step " << i;
        EXPECT_LT((robotPoint(setup, motion.boardTip[i]) - motion.robotTip[i]).norm(), 1e-9);
    }
    // Hovering before and after, pressed into the paper while writing.
    EXPECT_GT(motion.boardTip.front().z(), 0);
    EXPECT_GT(motion.boardTip.back().z(), 0);
    EXPECT_LT(motion.boardTip[(motion.writeBegin + motion.writeEnd) / 2].z(), 0);
    EXPECT_NEAR(motion.duration(), motion.timeStep * motion.steps(), 1e-12);
    EXPECT_EQ(motion.stepAt(0), 0u);
    EXPECT_EQ(motion.stepAt(1), motion.steps() - 1);
    EXPECT_EQ(motion.stepAt(7), motion.steps() - 1);
}

TEST(WritingMotion, InkGrowsAsTheArmWrites) {
    const WritingSetup setup = defaultWritingSetup();
    const WritingMotion motion = planWritingMotion(setup, fixture("na"));
    // Still hovering at the settle point: no ink yet (the descent onto the first point is the
    // press, 起笔, and inks).
    ASSERT_GT(motion.boardTip[10].z(), 0);
    const GrayImage none = boardInkAfter(setup, motion, 10, 4);
    const GrayImage half =
        boardInkAfter(setup, motion, (motion.writeBegin + motion.writeEnd) / 2, 4);
    const GrayImage all = boardInkAfter(setup, motion, motion.steps(), 4);
    EXPECT_EQ(all.width, 480);
    EXPECT_EQ(all.height, 480);
    EXPECT_EQ(inkSum(none), 0.0);
    EXPECT_GT(inkSum(half), 0.0);
    EXPECT_GT(inkSum(all), 1.5 * inkSum(half));
    for (std::size_t i = 0; i < all.pixels.size(); ++i) {
        // The mark's current end is stamped with its tail along the motion so far, so it may
        // differ slightly from the finished stroke's; ink itself never disappears.
        ASSERT_GE(all.pixels[i] + 0.01f, half.pixels[i]) << "ink vanished at pixel " << i;
    }
}

TEST(WritingMotion, RejectsAnInvalidTrajectory) {
    StrokeTrajectory bad;
    bad.points = {{0.2, 0.2, 1}, {1.5, 0.2, 1}};
    EXPECT_THROW(planWritingMotion(defaultWritingSetup(), bad), InputError);
}
