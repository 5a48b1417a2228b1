// SPDX-License-Identifier: Apache-2.0
#include "render/orbit_view.h"

#include <cmath>
#include <sstream>

#include <Eigen/Geometry>

#include "core/errors.h"

namespace calligraphy::render {

namespace {
constexpr double kDegree = M_PI / 180.0;
}

OrbitView defaultOrbitView() {
    return OrbitView{};
}

void checkOrbitView(const OrbitView& view) {
    std::ostringstream why;
    if (!std::isfinite(view.azimuth) || !std::isfinite(view.elevation) ||
        !std::isfinite(view.distance) || !std::isfinite(view.fieldOfView) ||
        !view.target.allFinite()) {
        why << "camera: every value must be a finite number";
    } else if (!(view.elevation > -90 && view.elevation < 90)) {
        why << "camera: elevation " << view.elevation
            << "° is outside (−90°, 90°) (straight up or down has no horizon to orbit)";
    } else if (!(view.distance > 0)) {
        why << "camera: distance " << view.distance << " mm must be positive";
    } else if (!(view.fieldOfView > 0 && view.fieldOfView < 180)) {
        why << "camera: field of view " << view.fieldOfView << "° must be in (0°, 180°)";
    } else {
        return;
    }
    throw InputError(why.str());
}

Eigen::Vector3d eyePosition(const OrbitView& view) {
    const double a = view.azimuth * kDegree, e = view.elevation * kDegree;
    return view.target + view.distance * Eigen::Vector3d(std::cos(e) * std::cos(a),
                                                         std::cos(e) * std::sin(a), std::sin(e));
}

Eigen::Matrix4f lookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
                       const Eigen::Vector3d& up) {
    const Eigen::Vector3d forward = (target - eye).normalized();
    const Eigen::Vector3d side = forward.cross(up).normalized();
    const Eigen::Vector3d trueUp = side.cross(forward);
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    m.block<1, 3>(0, 0) = side.transpose();
    m.block<1, 3>(1, 0) = trueUp.transpose();
    m.block<1, 3>(2, 0) = -forward.transpose();
    m(0, 3) = -side.dot(eye);
    m(1, 3) = -trueUp.dot(eye);
    m(2, 3) = forward.dot(eye);
    return m.cast<float>();
}

Eigen::Matrix4f viewMatrix(const OrbitView& view) {
    return lookAt(eyePosition(view), view.target, Eigen::Vector3d::UnitZ());
}

Eigen::Matrix4f projectionMatrix(const OrbitView& view, double aspect, double nearPlane,
                                 double farPlane) {
    const double f = 1.0 / std::tan(0.5 * view.fieldOfView * kDegree);
    Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
    m(0, 0) = f / aspect;
    m(1, 1) = f;
    m(2, 2) = (farPlane + nearPlane) / (nearPlane - farPlane);
    m(2, 3) = 2 * farPlane * nearPlane / (nearPlane - farPlane);
    m(3, 2) = -1;
    return m.cast<float>();
}

Eigen::Matrix4f orthographic(double left, double right, double bottom, double top, double nearPlane,
                             double farPlane) {
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    m(0, 0) = 2 / (right - left);
    m(1, 1) = 2 / (top - bottom);
    m(2, 2) = -2 / (farPlane - nearPlane);
    m(0, 3) = -(right + left) / (right - left);
    m(1, 3) = -(top + bottom) / (top - bottom);
    m(2, 3) = -(farPlane + nearPlane) / (farPlane - nearPlane);
    return m.cast<float>();
}

}  // namespace calligraphy::render
