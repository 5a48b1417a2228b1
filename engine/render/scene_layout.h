// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "render/mesh.h"
#include "render/scene_state.h"

namespace calligraphy::render {

/// Which shared mesh a part is drawn with (scaled and placed by its model matrix), or the
/// hairs, whose mesh is rebuilt for each pose (they splay when pressed).
enum class Shape { Box, Cylinder, Sphere, Hair };

/// How a part's fragments are coloured: plainly, as the paper on the board (ink texture and
/// practice grid), as the wooden table, or as the brush hairs (dry at the ferrule, inked at the
/// tip: `color` → `secondColor` along the hairs).
enum class Surface { Plain, Paper, Table, Hair };

struct Material {
    Eigen::Vector3f color{0.8f, 0.8f, 0.8f};  ///< linear RGB albedo
    Eigen::Vector3f secondColor{0, 0, 0};     ///< Hair: the inked tip's colour
    float specular = 0.2f;                    ///< strength of the highlight
    float shininess = 32;                     ///< Blinn–Phong exponent
    Surface surface = Surface::Plain;
};

struct ScenePart {
    std::string name;  ///< "upper arm", "board", … (tests and debugging)
    Shape shape = Shape::Box;
    Eigen::Matrix4f model = Eigen::Matrix4f::Identity();  ///< mesh → robot frame (mm)
    Material material;
};

/// The scene as parts to draw, computed on the CPU from a SceneState with the robot code's
/// own forward kinematics (no GL): the table, the felt mat, the board, the base column, the
/// links, the joints and the brush.
struct SceneLayout {
    std::vector<ScenePart> parts;
    Mesh hairMesh;             ///< the hairs' surface in the part's mesh frame
    Eigen::Vector3d brushTip;  ///< mm, robot frame: forwardKinematics' oMtip
    double brushDepth = 0;     ///< mm the tip is pressed below the paper (0 above it)
    double tableTop = 0;       ///< z of the table's surface, mm
    float hairInkStart = 0;    ///< Hair gradient: mesh z where the ink begins …
    float hairInkFull = 0;     ///< … and where it is full
};

SceneLayout layoutScene(const SceneState& state);

}  // namespace calligraphy::render
