// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <Eigen/Core>

namespace calligraphy::render {

/// An orbit camera about a target point, in the robot frame (mm, z up; see ArmModel). The eye
/// is at target + distance · (cos e · cos a, cos e · sin a, sin e) for azimuth a (degrees,
/// counter-clockwise seen from above, 0 = on the robot's +x axis, looking back at it) and
/// elevation e (degrees above the table). Defaults: from the robot's left and a little behind
/// it, above the table — the arm in profile as in the paper's Fig. 9, on the key light's side;
/// the page turned a quarter (its top to the left) rather than upside down as a view from the
/// front would show it, and the ink left behind the brush in view as strokes run rightwards
/// and down the page.
struct OrbitView {
    double azimuth = 118;                ///< degrees
    double elevation = 26;               ///< degrees, in (−90, 90)
    double distance = 560;               ///< mm from the target
    Eigen::Vector3d target{135, 5, 85};  ///< mm, robot frame
    double fieldOfView = 34;             ///< degrees, vertical
};

/// The view a `render` without camera options shows (the defaults above).
OrbitView defaultOrbitView();

/// Throws InputError naming the value when the view cannot be drawn (elevation outside
/// (−90°, 90°), distance or field of view not positive, field of view ≥ 180°, a NaN).
void checkOrbitView(const OrbitView& view);

Eigen::Vector3d eyePosition(const OrbitView& view);

/// World (robot frame) → eye space, looking at the target with z up.
Eigen::Matrix4f viewMatrix(const OrbitView& view);

/// OpenGL perspective projection for the view's field of view and `aspect` = width / height.
Eigen::Matrix4f projectionMatrix(const OrbitView& view, double aspect, double nearPlane,
                                 double farPlane);

/// A right-handed look-at matrix (gluLookAt).
Eigen::Matrix4f lookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
                       const Eigen::Vector3d& up);

/// An OpenGL orthographic projection (glOrtho).
Eigen::Matrix4f orthographic(double left, double right, double bottom, double top, double nearPlane,
                             double farPlane);

}  // namespace calligraphy::render
