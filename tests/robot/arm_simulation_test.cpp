// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include "core/errors.h"
#include "robot/arm_simulation.h"
#include "trajectory/smooth_path.h"
#include "trajectory/timed_path.h"

using namespace calligraphy;

namespace {

// A 横 of the paper's size (γ = 60 mm) as robot-frame tip commands at 1 kHz.
std::vector<Eigen::Vector3d> horizontalStroke(const WritingSetup& setup) {
    const SmoothPath path({{0.1, 0.5, 2}, {0.5, 0.55, 3}, {0.9, 0.5, 2}});
    const TimedPath timed = timePath(path, setup.mapping, setup.timing);
    std::vector<Eigen::Vector3d> commands;
    for (const Eigen::Vector3d& board : timed.board) {
        commands.push_back(robotPoint(setup, board));
    }
    return commands;
}

}  // namespace

TEST(ArmSimulation, TheBulletArmAtRestIsWhereForwardKinematicsPutsIt) {
    const WritingSetup setup = defaultWritingSetup();
    const Eigen::Vector3d hover = robotPoint(setup, {60, 60, 8});
    const SimulationRecord record = simulateArm(setup, {hover});
    ASSERT_EQ(record.tip.size(), 1u);
    EXPECT_LT((record.tip[0] - hover).norm(), 1e-3);  // float precision of Bullet, in mm
    EXPECT_NEAR(record.depth[0], -8, 1e-3);           // 8 mm above the board collider
}

TEST(ArmSimulation, TheTipFollowsAStrokeOfThePapersSizeWithinAMillimetre) {
    const WritingSetup setup = defaultWritingSetup();
    const auto commands = horizontalStroke(setup);
    const SimulationRecord record = simulateArm(setup, commands);
    ASSERT_EQ(record.tip.size(), commands.size());
    EXPECT_LT(record.tracking.rms, 1.0);
    EXPECT_LT(record.tracking.max, 2.0);
    EXPECT_GT(record.tracking.rms, 0.0);  // a real simulation lags a little
    // The brush pressed into the paper while writing (depth from the board collider).
    double deepest = 0;
    for (double depth : record.depth) {
        deepest = std::max(deepest, depth);
    }
    EXPECT_GT(deepest, 2.5);
    EXPECT_LT(deepest, 3.5);
    // The passive joint kept the last link level: θ4 = −(θ2 + θ3).
    for (const JointVector& q : record.joints) {
        EXPECT_NEAR(q[3], -(q[1] + q[2]), 1e-3);
    }
}

TEST(ArmSimulation, SameCommandsSameResult) {
    const WritingSetup setup = defaultWritingSetup();
    const auto commands = horizontalStroke(setup);
    const SimulationRecord a = simulateArm(setup, commands);
    const SimulationRecord b = simulateArm(setup, commands);
    ASSERT_EQ(a.tip.size(), b.tip.size());
    for (std::size_t i = 0; i < a.tip.size(); ++i) {
        ASSERT_EQ(a.tip[i], b.tip[i]) << i;
    }
    EXPECT_EQ(a.tracking.rms, b.tracking.rms);
    EXPECT_EQ(a.tracking.max, b.tracking.max);
}

TEST(ArmSimulation, AnUnreachableCommandIsAnError) {
    const WritingSetup setup = defaultWritingSetup();
    EXPECT_THROW(simulateArm(setup, {robotPoint(setup, {60, 60, 0}), {600, 0, 0}}), InputError);
}
