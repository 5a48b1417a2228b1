// SPDX-License-Identifier: Apache-2.0
#include "robot/arm_model.h"

#include <cmath>
#include <sstream>

#include "core/errors.h"

namespace calligraphy {

namespace {

constexpr double kDegree = M_PI / 180.0;
// Closer than this to the base axis, θ1 is undefined.
constexpr double kAxisTolerance = 1e-6;  // mm

// The modified-DH link transform RotX(α) · TransX(a) · RotZ(θ) · TransZ(d).
Eigen::Isometry3d dhLink(double alpha, double a, double d, double theta) {
    Eigen::Isometry3d link = Eigen::Isometry3d::Identity();
    link.rotate(Eigen::AngleAxisd(alpha, Eigen::Vector3d::UnitX()));
    link.translate(Eigen::Vector3d(a, 0, 0));
    link.rotate(Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()));
    link.translate(Eigen::Vector3d(0, 0, d));
    return link;
}

std::string describePoint(const Eigen::Vector3d& p) {
    std::ostringstream text;
    text.precision(6);
    text << "(" << p.x() << ", " << p.y() << ", " << p.z() << ") mm";
    return text.str();
}

}  // namespace

ArmModel paperArm() {
    ArmModel model;
    model.limits = {
        JointRange{-90 * kDegree, 90 * kDegree}, JointRange{-10 * kDegree, 120 * kDegree},
        JointRange{-160 * kDegree, -5 * kDegree}, JointRange{-60 * kDegree, 150 * kDegree}};
    return model;
}

void forwardKinematics(const ArmModel& model, ArmData& data, const JointVector& q) {
    data.oMi[0] = Eigen::Isometry3d::Identity();
    data.oMi[1] = data.oMi[0] * dhLink(0, 0, model.d, q[0]);
    data.oMi[2] = data.oMi[1] * dhLink(M_PI / 2, 0, 0, q[1]);
    data.oMi[3] = data.oMi[2] * dhLink(0, model.a1, 0, q[2]);
    data.oMi[4] = data.oMi[3] * dhLink(0, model.a2, 0, q[3]);
    // Frame 4's y axis is the vertical when the last link is level, so the hanging brush is −y4.
    data.oMtip = data.oMi[4] * Eigen::Translation3d(model.a3, -model.brushLength, 0);
}

Eigen::Vector3d tipPosition(const ArmModel& model, const JointVector& q) {
    ArmData data;
    forwardKinematics(model, data, q);
    return data.oMtip.translation();
}

std::optional<JointVector> tryInverseKinematics(const ArmModel& model, const Eigen::Vector3d& tip,
                                                std::string* reason) {
    const auto fail = [&](const std::string& why) -> std::optional<JointVector> {
        if (reason != nullptr) {
            *reason = why;
        }
        return std::nullopt;
    };
    if (!tip.allFinite()) {
        return fail("it is not a finite point");
    }
    const double radial = std::hypot(tip.x(), tip.y());
    if (radial < kAxisTolerance) {
        return fail("it is on the base axis, where the base angle θ1 is undefined");
    }
    JointVector q;
    q[0] = std::atan2(tip.y(), tip.x());
    const double c1 = std::cos(q[0]), s1 = std::sin(q[0]);
    const double rho = tip.x() * c1 + tip.y() * s1 - model.a3;
    const double h = tip.z() - model.d + model.brushLength;
    const double c3 =
        (rho * rho + h * h - model.a1 * model.a1 - model.a2 * model.a2) / (2 * model.a1 * model.a2);
    if (c3 > 1 || c3 < -1) {
        std::ostringstream why;
        why << "it is out of the arm's reach (the wrist would be " << std::hypot(rho, h)
            << " mm from the shoulder; the arm reaches " << std::abs(model.a1 - model.a2) << "–"
            << model.a1 + model.a2 << " mm)";
        return fail(why.str());
    }
    const double s3 = -std::sqrt(std::max(0.0, 1 - c3 * c3));  // elbow up
    q[2] = std::atan2(s3, c3);
    const double k1 = model.a1 + model.a2 * c3, k2 = model.a2 * s3;
    q[1] = std::atan2(k1 * h - k2 * rho, k1 * rho + k2 * h);
    q[3] = -(q[1] + q[2]);
    for (int joint = 0; joint < 4; ++joint) {
        const JointRange& range = model.limits[static_cast<std::size_t>(joint)];
        if (q[joint] < range.lower || q[joint] > range.upper) {
            std::ostringstream why;
            why << "joint " << joint + 1 << " would be at " << q[joint] / kDegree
                << "°, outside its limits [" << range.lower / kDegree << "°, "
                << range.upper / kDegree << "°]";
            return fail(why.str());
        }
    }
    return q;
}

JointVector inverseKinematics(const ArmModel& model, const Eigen::Vector3d& tip) {
    std::string reason;
    const auto q = tryInverseKinematics(model, tip, &reason);
    if (!q) {
        throw InputError("brush tip target " + describePoint(tip) + " is unreachable: " + reason);
    }
    return *q;
}

}  // namespace calligraphy
