// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>

#include "core/errors.h"
#include "render/mesh.h"
#include "render/orbit_view.h"
#include "render/scene_layout.h"
#include "render/writing_render.h"
#include "render_fixture.h"

using namespace calligraphy;
using namespace calligraphy::render;
namespace ct = calligraphy::testing;

namespace {

// Lowest z of the hairs in the robot frame.
double lowestHair(const SceneLayout& layout) {
    const auto hairs = std::find_if(layout.parts.begin(), layout.parts.end(),
                                    [](const ScenePart& p) { return p.shape == Shape::Hair; });
    EXPECT_NE(hairs, layout.parts.end());
    double lowest = std::numeric_limits<double>::infinity();
    const Eigen::Matrix4d model = hairs->model.cast<double>();
    for (std::size_t i = 0; i < layout.hairMesh.vertices.size(); i += Mesh::kFloatsPerVertex) {
        const Eigen::Vector4d p(layout.hairMesh.vertices[i], layout.hairMesh.vertices[i + 1],
                                layout.hairMesh.vertices[i + 2], 1);
        lowest = std::min(lowest, (model * p).z());
    }
    return lowest;
}

}  // namespace

TEST(SceneLayout, TheBrushTipIsWhereTheKinematicsPutIt) {
    const WritingSetup setup = defaultWritingSetup();
    const WritingMotion motion = planWritingMotion(setup, ct::hengzhegouTrajectory());
    for (const std::size_t step : {std::size_t{0}, motion.writeBegin + 200, motion.steps() - 1}) {
        const SceneState state = writingScene(setup, motion, step);
        const SceneLayout layout = layoutScene(state);
        EXPECT_LT((layout.brushTip - motion.robotTip[step]).norm(), 1e-6) << step;
        const double depth = std::max(0.0, -motion.boardTip[step].z());
        EXPECT_NEAR(layout.brushDepth, depth, 1e-6);
        // Hovering, the hairs end at the tip; pressed, at the paper (they bend, not pierce).
        EXPECT_NEAR(lowestHair(layout), std::max(layout.brushTip.z(), 0.0), 1e-3) << step;
    }
}

TEST(SceneLayout, PartsFollowTheJoints) {
    SceneState a, b;
    b.joints[0] += 0.3;  // the base turns: every part above the turret moves, the board stays
    const SceneLayout la = layoutScene(a), lb = layoutScene(b);
    ASSERT_EQ(la.parts.size(), lb.parts.size());
    for (std::size_t i = 0; i < la.parts.size(); ++i) {
        const bool fixed = la.parts[i].name == "table" || la.parts[i].name == "board" ||
                           la.parts[i].name == "felt" || la.parts[i].name == "base plate" ||
                           la.parts[i].name == "base ring" || la.parts[i].name == "turret";
        EXPECT_EQ(fixed, la.parts[i].model.isApprox(lb.parts[i].model)) << la.parts[i].name;
    }
}

TEST(Mesh, LatheIsClosedWithOutwardNormals) {
    const Mesh cylinder = cylinderMesh(16);
    ASSERT_EQ(cylinder.indices.size() % 3, 0u);
    for (std::size_t i = 0; i < cylinder.vertices.size(); i += Mesh::kFloatsPerVertex) {
        const Eigen::Vector3f p(cylinder.vertices[i], cylinder.vertices[i + 1],
                                cylinder.vertices[i + 2]);
        const Eigen::Vector3f n(cylinder.vertices[i + 3], cylinder.vertices[i + 4],
                                cylinder.vertices[i + 5]);
        EXPECT_NEAR(n.norm(), 1.0f, 1e-5f);
        // Outward: away from the axis' middle.
        EXPECT_GT(n.dot(p - Eigen::Vector3f(0, 0, 0.5f)), 0.0f);
    }
    // Triangles wind counter-clockwise seen from outside: their normal agrees with the vertex's.
    for (std::size_t t = 0; t < cylinder.indices.size(); t += 3) {
        Eigen::Vector3f p[3];
        Eigen::Vector3f normal = Eigen::Vector3f::Zero();
        for (int k = 0; k < 3; ++k) {
            const std::size_t v = cylinder.indices[t + k] * Mesh::kFloatsPerVertex;
            p[k] = {cylinder.vertices[v], cylinder.vertices[v + 1], cylinder.vertices[v + 2]};
            normal += Eigen::Vector3f(cylinder.vertices[v + 3], cylinder.vertices[v + 4],
                                      cylinder.vertices[v + 5]);
        }
        const Eigen::Vector3f face = (p[1] - p[0]).cross(p[2] - p[0]);
        if (face.norm() > 1e-6f) {
            EXPECT_GT(face.dot(normal), 0.0f) << "triangle " << t / 3;
        }
    }
}

TEST(OrbitView, TheEyeLooksAtTheTarget) {
    OrbitView view;
    view.azimuth = -90;
    view.elevation = 0;
    view.distance = 500;
    view.target = {100, 0, 50};
    EXPECT_LT((eyePosition(view) - Eigen::Vector3d(100, -500, 50)).norm(), 1e-9);
    const Eigen::Vector4f target = viewMatrix(view) * Eigen::Vector4f(100, 0, 50, 1);
    EXPECT_NEAR(target.x(), 0, 1e-3);
    EXPECT_NEAR(target.y(), 0, 1e-3);
    EXPECT_NEAR(target.z(), -500, 1e-3);  // straight ahead, in front of the eye
}

TEST(OrbitView, BadViewsAreNamed) {
    OrbitView view;
    view.elevation = 90;
    EXPECT_THROW(checkOrbitView(view), InputError);
    view = OrbitView{};
    view.distance = 0;
    EXPECT_THROW(checkOrbitView(view), InputError);
    view = OrbitView{};
    view.fieldOfView = std::nan("");
    EXPECT_THROW(checkOrbitView(view), InputError);
}
