// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>
#include <vector>

namespace calligraphy::render {

/// Triangles on the CPU, ready for a vertex buffer: per vertex x, y, z, nx, ny, nz (floats,
/// interleaved), and three indices per triangle, counter-clockwise seen from outside.
struct Mesh {
    std::vector<float> vertices;
    std::vector<std::uint32_t> indices;

    static constexpr int kFloatsPerVertex = 6;
    std::uint32_t vertexCount() const {
        return static_cast<std::uint32_t>(vertices.size() / kFloatsPerVertex);
    }
    void addVertex(float x, float y, float z, float nx, float ny, float nz);
};

/// The unit cube [−½, ½]³ with flat faces.
Mesh boxMesh();

/// A sphere of radius 1 about the origin.
Mesh sphereMesh(int rings, int segments);

/// One point of a surface of revolution about z: height z and radius r ≥ 0.
struct ProfilePoint {
    float z = 0;
    float radius = 0;
};

/// The surface swept by `profile` (ordered by z, either way) around the z axis, with smooth
/// normals along the profile and flat caps closing any end whose radius is above zero: a
/// cylinder is {{0, 1}, {1, 1}}, a cone {{0, 1}, {1, 0}}, the brush's hairs a bellied taper.
Mesh latheMesh(const std::vector<ProfilePoint>& profile, int segments);

/// The cylinder of radius 1 from z = 0 to z = 1, closed.
Mesh cylinderMesh(int segments);

}  // namespace calligraphy::render
