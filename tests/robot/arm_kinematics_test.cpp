// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <cmath>

#include "core/errors.h"
#include "robot/arm_model.h"
#include "robot/writing_setup.h"

using namespace calligraphy;

namespace {

constexpr double kDegree = M_PI / 180;

std::string reasonFor(const ArmModel& arm, const Eigen::Vector3d& tip) {
    std::string reason;
    EXPECT_FALSE(tryInverseKinematics(arm, tip, &reason)) << tip.transpose();
    return reason;
}

}  // namespace

TEST(ArmKinematics, ForwardKinematicsOfTheStretchedArmFollowsTable2) {
    const ArmModel arm = paperArm();
    ArmData data;
    forwardKinematics(arm, data, JointVector::Zero());
    EXPECT_TRUE(data.oMtip.translation().isApprox(
        Eigen::Vector3d(140 + 160 + 70, 0, 103 - arm.brushLength)));
    // Joint 2 sits on top of the base column; the elbow a1 further out.
    EXPECT_TRUE(data.oMi[2].translation().isApprox(Eigen::Vector3d(0, 0, 103)));
    EXPECT_TRUE(data.oMi[3].translation().isApprox(Eigen::Vector3d(140, 0, 103)));
    // θ2 = 90°: the upper arm points straight up; θ1 = 90° turns the arm to the robot's left.
    JointVector q(90 * kDegree, 90 * kDegree, 0, -90 * kDegree);
    forwardKinematics(arm, data, q);
    EXPECT_TRUE(data.oMi[4].translation().isApprox(Eigen::Vector3d(0, 0, 103 + 300), 1e-12));
    EXPECT_TRUE(
        data.oMtip.translation().isApprox(Eigen::Vector3d(0, 70, 403 - arm.brushLength), 1e-12));
}

TEST(ArmKinematics, InverseRoundTripsOverAGridOfTheWorkspace) {
    const ArmModel arm = paperArm();
    int solved = 0;
    for (double x = 100; x <= 340; x += 10) {
        for (double y = -200; y <= 200; y += 20) {
            for (double z = -40; z <= 120; z += 10) {
                const Eigen::Vector3d tip(x, y, z);
                const auto q = tryInverseKinematics(arm, tip);
                if (!q) {
                    continue;
                }
                ++solved;
                EXPECT_LT((tipPosition(arm, *q) - tip).norm(), 1e-6) << tip.transpose();
                EXPECT_NEAR((*q)[3], -((*q)[1] + (*q)[2]), 1e-12);  // Eq. 19: last link level
                ArmData data;
                forwardKinematics(arm, data, *q);
                EXPECT_NEAR(data.oMi[4].linear()(2, 0), 0, 1e-12);  // x4 horizontal
                for (int joint = 0; joint < 4; ++joint) {
                    EXPECT_GE((*q)[joint], arm.limits[static_cast<std::size_t>(joint)].lower);
                    EXPECT_LE((*q)[joint], arm.limits[static_cast<std::size_t>(joint)].upper);
                }
            }
        }
    }
    EXPECT_GT(solved, 2000);  // the grid mostly lies in the workspace
}

TEST(ArmKinematics, JointAnglesRoundTripThroughForwardKinematics) {
    const ArmModel arm = paperArm();
    for (double t1 = -80; t1 <= 80; t1 += 20) {
        for (double t2 = 0; t2 <= 110; t2 += 10) {
            for (double t3 = -150; t3 <= -10; t3 += 10) {
                const JointVector q(t1 * kDegree, t2 * kDegree, t3 * kDegree, -(t2 + t3) * kDegree);
                // Strictly inside the passive joint's range (its ends round either way).
                if (q[3] <= arm.limits[3].lower + 1e-9 || q[3] >= arm.limits[3].upper - 1e-9) {
                    continue;
                }
                const Eigen::Vector3d tip = tipPosition(arm, q);
                if (std::hypot(tip.x(), tip.y()) - arm.a3 < 0) {
                    continue;  // the wrist behind the axis: the other base solution, not ours
                }
                const JointVector back = inverseKinematics(arm, tip);
                EXPECT_LT((back - q).norm(), 1e-8) << q.transpose() / kDegree;
            }
        }
    }
}

TEST(ArmKinematics, UnreachablePointsAndJointLimitsAreErrorsNotWrongPoses) {
    const ArmModel arm = paperArm();
    EXPECT_NE(reasonFor(arm, {500, 0, 0}).find("out of the arm's reach"), std::string::npos);
    EXPECT_NE(reasonFor(arm, {0, 0, 50}).find("base axis"), std::string::npos);
    // Behind the robot: θ1 = 180° is outside [−90°, 90°].
    EXPECT_NE(reasonFor(arm, {-200, 0, 0}).find("joint 1"), std::string::npos);
    // Close in and low: the elbow would have to fold beyond −160°.
    EXPECT_NE(reasonFor(arm, {90, 0, 0}).find("joint 3"), std::string::npos)
        << reasonFor(arm, {90, 0, 0});
    EXPECT_NE(reasonFor(arm, {200, 0, std::nan("")}).find("finite"), std::string::npos);
    try {
        inverseKinematics(arm, {500, 0, 0});
        FAIL() << "no error";
    } catch (const InputError& error) {
        EXPECT_NE(std::string(error.what()).find("(500, 0, 0) mm"), std::string::npos)
            << error.what();
    }
}

TEST(WritingSetup, TheWholeWritingAreaIsReachableAndBadSetUpsAreRefused) {
    const WritingSetup setup = defaultWritingSetup();
    EXPECT_NO_THROW(checkWritingSetup(setup));
    // Every point of the stroke box, at every pressure, on a finer grid than the check's.
    for (int i = 0; i <= 40; ++i) {
        for (int j = 0; j <= 40; ++j) {
            for (double pressure : {0.0, 2.5, 5.0}) {
                const Eigen::Vector3d board =
                    boardPoint(setup.mapping, {i / 40.0, j / 40.0, pressure});
                EXPECT_TRUE(tryInverseKinematics(setup.arm, robotPoint(setup, board)));
            }
        }
    }
    // Board page-up is robot forward; its centre is 205 mm in front of the base.
    EXPECT_TRUE(robotPoint(setup, {60, 60, 0}).isApprox(Eigen::Vector3d(205, 0, 0)));
    EXPECT_TRUE(robotPoint(setup, {60, 120, 0}).isApprox(Eigen::Vector3d(265, 0, 0)));

    WritingSetup far = setup;
    far.board.robotFromBoard.translation().x() += 150;
    try {
        checkWritingSetup(far);
        FAIL() << "an unreachable set-up was accepted";
    } catch (const InputError& error) {
        EXPECT_NE(std::string(error.what()).find("unreachable"), std::string::npos) << error.what();
    }
    WritingSetup deep = setup;
    deep.mapping.depthPerPressure = 6;  // 30 mm at full pressure, beyond the 25 mm hairs
    EXPECT_THROW(checkWritingSetup(deep), InputError);
    WritingSetup offBoard = setup;
    offBoard.mapping.gamma = 100;
    EXPECT_THROW(checkWritingSetup(offBoard), InputError);
}
