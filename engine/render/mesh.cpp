// SPDX-License-Identifier: Apache-2.0
#include "render/mesh.h"

#include <cmath>
#include <stdexcept>

namespace calligraphy::render {

namespace {

constexpr float kPi = 3.14159265358979f;

// Quad (a, b, c, d) counter-clockwise as two triangles.
void addQuad(Mesh& mesh, std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
    mesh.indices.insert(mesh.indices.end(), {a, b, c, a, c, d});
}

// A flat disc at height z facing +z (up = true) or −z, of radius r.
void addCap(Mesh& mesh, float z, float radius, bool up, int segments) {
    const float nz = up ? 1.0f : -1.0f;
    const std::uint32_t centre = mesh.vertexCount();
    mesh.addVertex(0, 0, z, 0, 0, nz);
    for (int s = 0; s <= segments; ++s) {
        const float angle = 2 * kPi * static_cast<float>(s) / static_cast<float>(segments);
        mesh.addVertex(radius * std::cos(angle), radius * std::sin(angle), z, 0, 0, nz);
    }
    for (int s = 0; s < segments; ++s) {
        const std::uint32_t a = centre + 1 + static_cast<std::uint32_t>(s);
        if (up) {
            mesh.indices.insert(mesh.indices.end(), {centre, a, a + 1});
        } else {
            mesh.indices.insert(mesh.indices.end(), {centre, a + 1, a});
        }
    }
}

}  // namespace

void Mesh::addVertex(float x, float y, float z, float nx, float ny, float nz) {
    vertices.insert(vertices.end(), {x, y, z, nx, ny, nz});
}

Mesh boxMesh() {
    Mesh mesh;
    // Each face: its normal and two in-plane axes u, v with u × v = normal.
    const float faces[6][9] = {{1, 0, 0, 0, 1, 0, 0, 0, 1}, {-1, 0, 0, 0, 0, 1, 0, 1, 0},
                               {0, 1, 0, 0, 0, 1, 1, 0, 0}, {0, -1, 0, 1, 0, 0, 0, 0, 1},
                               {0, 0, 1, 1, 0, 0, 0, 1, 0}, {0, 0, -1, 0, 1, 0, 1, 0, 0}};
    for (const auto& f : faces) {
        const std::uint32_t first = mesh.vertexCount();
        const float corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
        for (const auto& c : corners) {
            float p[3];
            for (int k = 0; k < 3; ++k) {
                p[k] = 0.5f * (f[k] + c[0] * f[3 + k] + c[1] * f[6 + k]);
            }
            mesh.addVertex(p[0], p[1], p[2], f[0], f[1], f[2]);
        }
        addQuad(mesh, first, first + 1, first + 2, first + 3);
    }
    return mesh;
}

Mesh sphereMesh(int rings, int segments) {
    if (rings < 2 || segments < 3) {
        throw std::invalid_argument("sphereMesh: needs at least 2 rings and 3 segments");
    }
    Mesh mesh;
    for (int r = 0; r <= rings; ++r) {
        const float polar = kPi * static_cast<float>(r) / static_cast<float>(rings);
        for (int s = 0; s <= segments; ++s) {
            const float azimuth = 2 * kPi * static_cast<float>(s) / static_cast<float>(segments);
            const float x = std::sin(polar) * std::cos(azimuth);
            const float y = std::sin(polar) * std::sin(azimuth);
            const float z = std::cos(polar);
            mesh.addVertex(x, y, z, x, y, z);
        }
    }
    const auto row = static_cast<std::uint32_t>(segments + 1);
    for (int r = 0; r < rings; ++r) {
        for (int s = 0; s < segments; ++s) {
            const std::uint32_t a =
                static_cast<std::uint32_t>(r) * row + static_cast<std::uint32_t>(s);
            addQuad(mesh, a, a + row, a + row + 1, a + 1);
        }
    }
    return mesh;
}

Mesh latheMesh(const std::vector<ProfilePoint>& profile, int segments) {
    if (profile.size() < 2 || segments < 3) {
        throw std::invalid_argument("latheMesh: needs at least 2 profile points and 3 segments");
    }
    Mesh mesh;
    const bool ascending = profile.back().z > profile.front().z;
    const std::size_t n = profile.size();
    // Normal of each profile segment in the (r, z) half-plane, pointing outwards.
    std::vector<float> segmentR(n - 1), segmentZ(n - 1);
    for (std::size_t i = 0; i + 1 < n; ++i) {
        float dz = profile[i + 1].z - profile[i].z, dr = profile[i + 1].radius - profile[i].radius;
        if (!ascending) {
            dz = -dz;
            dr = -dr;
        }
        const float length = std::hypot(dz, dr);
        segmentR[i] = length > 0 ? dz / length : 1;
        segmentZ[i] = length > 0 ? -dr / length : 0;
    }
    const std::uint32_t first = mesh.vertexCount();
    for (std::size_t i = 0; i < n; ++i) {
        // Smooth: average the normals of the segments meeting here.
        float nr = 0, nz = 0;
        if (i > 0) {
            nr += segmentR[i - 1];
            nz += segmentZ[i - 1];
        }
        if (i + 1 < n) {
            nr += segmentR[i];
            nz += segmentZ[i];
        }
        const float length = std::hypot(nr, nz);
        nr = length > 0 ? nr / length : 1;
        nz = length > 0 ? nz / length : 0;
        for (int s = 0; s <= segments; ++s) {
            const float angle = 2 * kPi * static_cast<float>(s) / static_cast<float>(segments);
            const float c = std::cos(angle), sn = std::sin(angle);
            mesh.addVertex(profile[i].radius * c, profile[i].radius * sn, profile[i].z, nr * c,
                           nr * sn, nz);
        }
    }
    const auto row = static_cast<std::uint32_t>(segments + 1);
    for (std::size_t i = 0; i + 1 < n; ++i) {
        for (int s = 0; s < segments; ++s) {
            const std::uint32_t a =
                first + static_cast<std::uint32_t>(i) * row + static_cast<std::uint32_t>(s);
            // Counter-clockwise from outside whichever way the profile runs.
            if (ascending) {
                addQuad(mesh, a, a + 1, a + row + 1, a + row);
            } else {
                addQuad(mesh, a, a + row, a + row + 1, a + 1);
            }
        }
    }
    const ProfilePoint& low = ascending ? profile.front() : profile.back();
    const ProfilePoint& high = ascending ? profile.back() : profile.front();
    if (low.radius > 0) {
        addCap(mesh, low.z, low.radius, false, segments);
    }
    if (high.radius > 0) {
        addCap(mesh, high.z, high.radius, true, segments);
    }
    return mesh;
}

Mesh cylinderMesh(int segments) {
    return latheMesh({{0, 1}, {1, 1}}, segments);
}

}  // namespace calligraphy::render
