// SPDX-License-Identifier: Apache-2.0
#include "render/scene_layout.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "robot/brush.h"

namespace calligraphy::render {

namespace {

// Sizes of what the kinematics leave open (mm, our choice): proportions of a desktop arm such
// as the paper's Fig. 3, scaled to Table 2's links.
constexpr double kMatThickness = 1.5;  // felt under the board
constexpr double kBaseRadius = 62;
constexpr double kBasePlateTop = 6;
constexpr double kTurretRadius = 40;
constexpr double kHandleRadius = 4.2;
constexpr double kHairRadius = 4.6;  // at the ferrule
constexpr double kFerruleLength = 9;
constexpr int kHairSegments = 40;

// Materials (linear RGB).
Material plain(float r, float g, float b, float specular = 0.25f, float shininess = 40) {
    Material m;
    m.color = {r, g, b};
    m.specular = specular;
    m.shininess = shininess;
    return m;
}
const Material kShell = plain(0.80f, 0.78f, 0.74f, 0.35f, 60);     // warm white plastic
const Material kDark = plain(0.055f, 0.060f, 0.068f, 0.45f, 70);   // anodised charcoal
const Material kAccent = plain(0.55f, 0.075f, 0.045f, 0.40f, 60);  // cinnabar caps
const Material kBamboo = plain(0.62f, 0.42f, 0.17f, 0.30f, 30);
const Material kBambooNode = plain(0.40f, 0.25f, 0.09f, 0.30f, 30);
const Material kLacquer = plain(0.025f, 0.02f, 0.018f, 0.7f, 90);
const Material kFelt = plain(0.045f, 0.050f, 0.060f, 0.03f, 8);

Eigen::Matrix4f toMatrix(const Eigen::Isometry3d& frame, const Eigen::Vector3d& scale) {
    Eigen::Affine3d placed(frame);
    placed.scale(scale);
    return placed.matrix().cast<float>();
}

// A box of `size` centred at `centre`, both in `frame`.
ScenePart box(const std::string& name, const Eigen::Isometry3d& frame,
              const Eigen::Vector3d& centre, const Eigen::Vector3d& size, const Material& m) {
    Eigen::Isometry3d at = frame * Eigen::Translation3d(centre);
    return {name, Shape::Box, toMatrix(at, size), m};
}

// Rotation taking the mesh's z axis to the frame's axis 0 (x), 1 (y) or 2 (z).
Eigen::Matrix3d zTo(int axis) {
    if (axis == 0) {
        return Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
    }
    if (axis == 1) {
        return Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
    }
    return Eigen::Matrix3d::Identity();
}

// A cylinder of `radius` along the frame's `axis`, from `from` to `to` along it, its axis
// through `centre` (the other two coordinates; the one along the axis is ignored).
ScenePart cylinder(const std::string& name, const Eigen::Isometry3d& frame, int axis,
                   Eigen::Vector3d centre, double from, double to, double radius,
                   const Material& m) {
    centre[axis] = from;
    Eigen::Isometry3d at = frame * Eigen::Translation3d(centre);
    at.rotate(zTo(axis));
    return {name, Shape::Cylinder, toMatrix(at, Eigen::Vector3d(radius, radius, to - from)), m};
}

// A joint hub: a dark disc along the joint's axis (z of its DH frame) with cinnabar caps.
void addJoint(std::vector<ScenePart>& parts, const std::string& name,
              const Eigen::Isometry3d& frame, double radius, double width) {
    parts.push_back(cylinder(name, frame, 2, {0, 0, 0}, -width / 2, width / 2, radius, kDark));
    const double capRadius = radius * 0.62, cap = 2.0;
    parts.push_back(cylinder(name + " cap", frame, 2, {0, 0, 0}, width / 2 - 0.5, width / 2 + cap,
                             capRadius, kAccent));
    parts.push_back(cylinder(name + " cap", frame, 2, {0, 0, 0}, -width / 2 - cap, -width / 2 + 0.5,
                             capRadius, kAccent));
}

// The hairs' profile from the ferrule (z = 0) down to the tip (z = −length): a bellied taper
// to a point; pressed `depth` mm into the paper the hairs shorten by the depth and their end
// splays to the footprint's radius (the same r(δ) the ink is stamped with).
std::vector<ProfilePoint> hairProfile(double length, double depth, const BrushModel& brush) {
    // Radius / ferrule radius at fractions of the length: a classic round brush's belly.
    const double shape[][2] = {{0.00, 1.00}, {0.12, 1.10}, {0.28, 1.13}, {0.45, 1.00}, {0.60, 0.80},
                               {0.74, 0.56}, {0.86, 0.32}, {0.95, 0.13}, {1.00, 0.00}};
    const double visible = std::max(length - depth, 0.25 * length);
    const double splay = footprintRadius(brush, depth);
    std::vector<ProfilePoint> profile;
    for (const auto& point : shape) {
        const double s = point[0];
        const double radius = kHairRadius * point[1] + splay * s * s * s;
        profile.push_back({static_cast<float>(-s * visible), static_cast<float>(radius)});
    }
    return profile;
}

}  // namespace

SceneLayout layoutScene(const SceneState& state) {
    const WritingSetup& setup = state.setup;
    const ArmModel& arm = setup.arm;
    const Board& board = setup.board;
    SceneLayout layout;
    std::vector<ScenePart>& parts = layout.parts;

    ArmData data;
    forwardKinematics(arm, data, state.joints);
    layout.brushTip = data.oMtip.translation();
    layout.brushDepth = std::max(0.0, -(board.robotFromBoard.inverse() * layout.brushTip).z());

    // The table carries the felt, the board on it, and the robot's base.
    const double matBottom = -board.thickness - kMatThickness;
    layout.tableTop = matBottom;
    const Eigen::Isometry3d world = Eigen::Isometry3d::Identity();
    Material table = plain(0.24f, 0.135f, 0.07f, 0.18f, 24);
    table.surface = Surface::Table;
    parts.push_back(box("table", world, {170, 0, matBottom - 15}, {1500, 1100, 30}, table));
    const Eigen::Isometry3d& boardFrame = board.robotFromBoard;
    parts.push_back(box("felt", boardFrame,
                        {board.width / 2, board.height / 2, -board.thickness - kMatThickness / 2},
                        {board.width + 22, board.height + 22, kMatThickness}, kFelt));
    Material paper = plain(0.86f, 0.83f, 0.76f, 0.06f, 12);
    paper.surface = Surface::Paper;
    parts.push_back(box("board", boardFrame,
                        {board.width / 2, board.height / 2, -board.thickness / 2},
                        {board.width, board.height, board.thickness}, paper));

    // The base column: a dark plate on the table, the turret (turns with θ1) and the yoke
    // that carries the shoulder.
    parts.push_back(
        cylinder("base plate", world, 2, {0, 0, 0}, matBottom, kBasePlateTop, kBaseRadius, kDark));
    parts.push_back(cylinder("base ring", world, 2, {0, 0, 0}, kBasePlateTop - 1, kBasePlateTop + 2,
                             kTurretRadius + 6, kAccent));
    const Eigen::Isometry3d& o1 = data.oMi[1];  // at the shoulder's height, turned by θ1
    parts.push_back(cylinder("turret", world, 2, {0, 0, 0}, kBasePlateTop + 2, arm.d - 30,
                             kTurretRadius, kShell));
    parts.push_back(box("yoke", o1, {0, 0, -34}, {72, 70, 16}, kDark));
    for (const double side : {-1.0, 1.0}) {
        parts.push_back(box("yoke cheek", o1, {0, side * 33, -14}, {54, 10, 52}, kShell));
    }
    // Frame 2's z axis is the shoulder's axis (horizontal); its x axis runs along the upper arm.
    addJoint(parts, "shoulder", data.oMi[2], 24, 56);
    parts.push_back(box("upper arm", data.oMi[2], {arm.a1 / 2, 0, 0}, {arm.a1, 34, 30}, kShell));
    addJoint(parts, "elbow", data.oMi[3], 21, 46);
    parts.push_back(box("forearm", data.oMi[3], {arm.a2 / 2, 0, 0}, {arm.a2, 28, 26}, kShell));
    addJoint(parts, "wrist", data.oMi[4], 17, 38);
    parts.push_back(
        box("end link", data.oMi[4], {(arm.a3 + 6) / 2, 0, 0}, {arm.a3 + 6, 22, 22}, kShell));

    // The brush: clamp, bamboo handle, black ferrule and hairs, hanging along −y4 from the
    // mount at the end link's tip. The brush frame has z = y4 (up) with its origin at the mount.
    Eigen::Isometry3d brushFrame = data.oMi[4] * Eigen::Translation3d(arm.a3, 0, 0);
    Eigen::Matrix3d axes;
    axes.col(0) = Eigen::Vector3d::UnitZ();
    axes.col(1) = Eigen::Vector3d::UnitX();
    axes.col(2) = Eigen::Vector3d::UnitY();
    brushFrame.rotate(axes);
    const double hair = std::min(setup.brush.hairLength, arm.brushLength * 0.6);
    const double ferruleBottom = -(arm.brushLength - hair);
    parts.push_back(cylinder("brush clamp", brushFrame, 2, {0, 0, 0}, -13, 13, 11, kDark));
    parts.push_back(cylinder("brush handle", brushFrame, 2, {0, 0, 0}, ferruleBottom + 2, 26,
                             kHandleRadius, kBamboo));
    for (const double node : {0.25, 0.62}) {
        const double z = ferruleBottom + node * (-ferruleBottom);
        parts.push_back(cylinder("bamboo node", brushFrame, 2, {0, 0, 0}, z - 1.2, z + 1.2,
                                 kHandleRadius + 0.5, kBambooNode));
    }
    parts.push_back(cylinder("ferrule", brushFrame, 2, {0, 0, 0}, ferruleBottom,
                             ferruleBottom + kFerruleLength, kHairRadius + 0.6, kLacquer));
    // Hairs: the mesh is in the brush frame, shifted to the ferrule's bottom.
    layout.hairMesh = latheMesh(hairProfile(hair, layout.brushDepth, setup.brush), kHairSegments);
    Material hairs = plain(0.80f, 0.72f, 0.55f, 0.25f, 20);
    hairs.secondColor = {0.012f, 0.012f, 0.014f};
    hairs.surface = Surface::Hair;
    const double visible = std::max(hair - layout.brushDepth, 0.25 * hair);
    layout.hairInkStart = static_cast<float>(-0.12 * visible);
    layout.hairInkFull = static_cast<float>(-0.45 * visible);
    parts.push_back(
        {"hairs", Shape::Hair,
         (brushFrame * Eigen::Translation3d(0, 0, ferruleBottom)).matrix().cast<float>(), hairs});
    return layout;
}

}  // namespace calligraphy::render
