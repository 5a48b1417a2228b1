// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <array>
#include <optional>
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace calligraphy {

/// Joint angles θ1…θ4 in radians (θ4 is the passive joint, always −(θ2 + θ3), Eq. 19).
using JointVector = Eigen::Vector4d;

struct JointRange {
    double lower = 0;  ///< rad
    double upper = 0;  ///< rad
};

/// The paper's 4-axis arm (§3.4, Fig. 4, Table 2), in the robot frame: origin on the base axis
/// at the height of the board's surface, z up, x forward (towards the board), y to the robot's
/// left; millimetres. Modified DH parameters (α_{i−1}, a_{i−1}, d_i, θ_i), Table 2:
///
///     i=1: 0,   0,  d, θ1     (base yaw about the vertical axis)
///     i=2: π/2, 0,  0, θ2     (shoulder; θ2 = elevation of the upper arm above horizontal)
///     i=3: 0,   a1, 0, θ3     (elbow)
///     i=4: 0,   a2, 0, θ4     (passive wrist, θ4 = −(θ2 + θ3): the last link stays level)
///
/// then the level link a3 along x4 to the brush mount, and the brush hanging straight down
/// (along −y4, the vertical) by `brushLength` to the tip of its relaxed hairs.
///
/// Joint limits (our choice; the paper gives none): θ1 ∈ [−90°, 90°] (the board is in front);
/// θ2 ∈ [−10°, 120°]; θ3 ∈ [−160°, −5°] — elbow up only, which makes the inverse unique and
/// keeps 5° away from the stretched-out singularity; θ4 ∈ [−60°, 150°] (the passive joint's
/// travel).
struct ArmModel {
    double d = 103;   ///< mm, base height (link offset d_1)
    double a1 = 140;  ///< mm, upper arm
    double a2 = 160;  ///< mm, forearm
    double a3 = 70;   ///< mm, level end link to the brush mount
    /// mm from the mount down to the relaxed hair tip (our choice: a 90 mm pen holder + brush).
    double brushLength = 90;
    std::array<JointRange, 4> limits{};
};

/// The arm of Table 2 with the limits above.
ArmModel paperArm();

/// Placements computed from a model and joint angles (Pinocchio's Model/Data split):
/// oMi[i] is frame i (DH) expressed in the robot frame o, i = 0…4; oMtip the brush tip
/// (frame 4 translated to the tip). Reusable scratch: no allocation per call.
struct ArmData {
    std::array<Eigen::Isometry3d, 5> oMi;
    Eigen::Isometry3d oMtip = Eigen::Isometry3d::Identity();
};

/// Forward kinematics from the DH parameters (q[3] is used as given, so a simulated arm's
/// measured θ4 can be checked; inverseKinematics sets it to −(θ2 + θ3)).
void forwardKinematics(const ArmModel& model, ArmData& data, const JointVector& q);

/// The brush tip's position (mm, robot frame) for joint angles q.
Eigen::Vector3d tipPosition(const ArmModel& model, const JointVector& q);

/// Closed-form inverse kinematics (the paper's Eq. 16–19, derived again; the printed 17–18 are
/// garbled). With ρ = px·c1 + py·s1 − a3 (reach of the wrist) and h = pz − d + brushLength:
///     θ1 = atan2(py, px)                                                          (16)
///     c3 = (ρ² + h² − a1² − a2²) / (2·a1·a2),  θ3 = atan2(−√(1 − c3²), c3)         (18)
///     θ2 = atan2((a1 + a2c3)·h − a2s3·ρ, (a1 + a2c3)·ρ + a2s3·h)                  (17)
///     θ4 = −(θ2 + θ3)                                                              (19)
/// Returns nothing, and says why in `reason` (when given), for a point on the base axis, out of
/// reach (c3 outside [−1, 1]) or needing a joint outside its limits.
std::optional<JointVector> tryInverseKinematics(const ArmModel& model, const Eigen::Vector3d& tip,
                                                std::string* reason = nullptr);

/// As tryInverseKinematics, throwing InputError that names the point and the reason.
JointVector inverseKinematics(const ArmModel& model, const Eigen::Vector3d& tip);

}  // namespace calligraphy
