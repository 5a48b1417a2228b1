// SPDX-License-Identifier: Apache-2.0
#include "render/scene_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "core/errors.h"
#include "render/gl_functions.h"
#include "render/gl_program.h"
#include "render/mesh.h"
#include "render/scene_layout.h"
#include "render/scene_shaders.h"

namespace calligraphy::render {

namespace {

constexpr int kShadowMapSize = 1024;
constexpr int kRoundSegments = 48;

// Lights (linear RGB; directions towards the light, robot frame): a warm key from behind the
// robot's left shoulder, so the arm's shadow falls forward across the board beside the
// stroke; a cool fill from the front right; sky and ground for the hemisphere ambient.
const Eigen::Vector3f kKeyDirection = Eigen::Vector3f(0.54f, 0.20f, 0.82f).normalized();
const Eigen::Vector3f kKeyColor(1.05f, 0.98f, 0.90f);
const Eigen::Vector3f kFillDirection = Eigen::Vector3f(-0.30f, -0.82f, 0.50f).normalized();
const Eigen::Vector3f kFillColor(0.22f, 0.24f, 0.28f);
const Eigen::Vector3f kSkyColor(0.40f, 0.42f, 0.46f);
const Eigen::Vector3f kGroundColor(0.16f, 0.14f, 0.12f);
// The backdrop (display values, not linear): a studio sweep, lighter at the top.
const Eigen::Vector3f kBackdropTop(0.80f, 0.82f, 0.85f);
const Eigen::Vector3f kBackdropBottom(0.60f, 0.61f, 0.63f);

struct GpuMesh {
    GLuint vao = 0;
    GLuint vertexBuffer = 0;
    GLuint indexBuffer = 0;
    GLsizei indexCount = 0;
};

GpuMesh upload(const GlFunctions& gl, const Mesh& mesh, GLenum usage, GpuMesh gpu = {}) {
    if (gpu.vao == 0) {
        gl.GenVertexArrays(1, &gpu.vao);
        gl.GenBuffers(1, &gpu.vertexBuffer);
        gl.GenBuffers(1, &gpu.indexBuffer);
    }
    gl.BindVertexArray(gpu.vao);
    gl.BindBuffer(GL_ARRAY_BUFFER, gpu.vertexBuffer);
    gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.vertices.size() * sizeof(float)),
                  mesh.vertices.data(), usage);
    gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, gpu.indexBuffer);
    gl.BufferData(GL_ELEMENT_ARRAY_BUFFER,
                  static_cast<GLsizeiptr>(mesh.indices.size() * sizeof(std::uint32_t)),
                  mesh.indices.data(), usage);
    const auto stride = static_cast<GLsizei>(Mesh::kFloatsPerVertex * sizeof(float));
    gl.EnableVertexAttribArray(0);
    gl.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, nullptr);
    gl.EnableVertexAttribArray(1);
    // GL's convention: a byte offset into the bound buffer passed as a pointer.
    gl.VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride,
                           reinterpret_cast<const void*>(3 * sizeof(float)));
    gpu.indexCount = static_cast<GLsizei>(mesh.indices.size());
    return gpu;
}

void release(const GlFunctions& gl, GpuMesh& mesh) {
    gl.DeleteBuffers(1, &mesh.vertexBuffer);
    gl.DeleteBuffers(1, &mesh.indexBuffer);
    gl.DeleteVertexArrays(1, &mesh.vao);
    mesh = {};
}

Eigen::Matrix3f normalMatrix(const Eigen::Matrix4f& model) {
    return model.topLeftCorner<3, 3>().inverse().transpose();
}

}  // namespace

struct SceneRenderer::Impl {
    GlFunctions gl;
    GlProgram scene;
    GlProgram shadow;
    GlProgram backdrop;
    GpuMesh box, cylinder, sphere, hair;
    GLuint emptyVao = 0;
    GLuint shadowTexture = 0;
    GLuint shadowFramebuffer = 0;
    GLuint inkTexture = 0;
    GrayImage uploadedInk;  // what inkTexture holds, to upload only on change
    bool inkUploaded = false;

    explicit Impl(const GlFunctions& functions)
        : gl(functions),
          scene(gl, "scene", kSceneVertexShader, kSceneFragmentShader),
          shadow(gl, "shadow", kShadowVertexShader, kShadowFragmentShader),
          backdrop(gl, "backdrop", kBackdropVertexShader, kBackdropFragmentShader) {
        GLint previousVao = 0;
        gl.GetIntegerv(GL_VERTEX_ARRAY_BINDING, &previousVao);
        box = upload(gl, boxMesh(), GL_STATIC_DRAW);
        cylinder = upload(gl, cylinderMesh(kRoundSegments), GL_STATIC_DRAW);
        sphere = upload(gl, sphereMesh(24, kRoundSegments), GL_STATIC_DRAW);
        gl.GenVertexArrays(1, &emptyVao);
        gl.BindVertexArray(static_cast<GLuint>(previousVao));

        GLint previousTexture = 0;
        gl.GetIntegerv(GL_TEXTURE_BINDING_2D, &previousTexture);
        gl.GenTextures(1, &shadowTexture);
        gl.BindTexture(GL_TEXTURE_2D, shadowTexture);
        gl.TexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, kShadowMapSize, kShadowMapSize, 0,
                      GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, nullptr);
        gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
        gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
        gl.GenTextures(1, &inkTexture);
        gl.BindTexture(GL_TEXTURE_2D, inkTexture);
        gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
        gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        gl.BindTexture(GL_TEXTURE_2D, static_cast<GLuint>(previousTexture));

        GLint previousFramebuffer = 0;
        gl.GetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &previousFramebuffer);
        gl.GenFramebuffers(1, &shadowFramebuffer);
        gl.BindFramebuffer(GL_FRAMEBUFFER, shadowFramebuffer);
        gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, shadowTexture,
                                0);
        gl.DrawBuffer(GL_NONE);
        gl.ReadBuffer(GL_NONE);
        const GLenum status = gl.CheckFramebufferStatus(GL_FRAMEBUFFER);
        gl.BindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previousFramebuffer));
        if (status != GL_FRAMEBUFFER_COMPLETE) {
            releaseAll();
            throw GlError("OpenGL: the shadow map framebuffer is incomplete (status " +
                          std::to_string(status) + ")");
        }
    }

    ~Impl() { releaseAll(); }

    void releaseAll() {
        for (GpuMesh* mesh : {&box, &cylinder, &sphere, &hair}) {
            if (mesh->vao != 0) {
                release(gl, *mesh);
            }
        }
        gl.DeleteVertexArrays(1, &emptyVao);
        gl.DeleteTextures(1, &shadowTexture);
        gl.DeleteTextures(1, &inkTexture);
        gl.DeleteFramebuffers(1, &shadowFramebuffer);
        emptyVao = shadowTexture = inkTexture = shadowFramebuffer = 0;
    }

    void uploadInk(const GrayImage& ink) {
        if (inkUploaded && ink.width == uploadedInk.width && ink.height == uploadedInk.height &&
            ink.pixels == uploadedInk.pixels) {
            return;
        }
        const GrayImage clean(1, 1, 0.0f);
        const GrayImage& source = ink.empty() ? clean : ink;
        std::vector<std::uint8_t> bytes(source.pixels.size());
        for (std::size_t i = 0; i < bytes.size(); ++i) {
            const float v = std::clamp(source.pixels[i], 0.0f, 1.0f);
            bytes[i] = static_cast<std::uint8_t>(std::lround(v * 255.0f));
        }
        gl.BindTexture(GL_TEXTURE_2D, inkTexture);
        gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
        gl.TexImage2D(GL_TEXTURE_2D, 0, GL_R8, source.width, source.height, 0, GL_RED,
                      GL_UNSIGNED_BYTE, bytes.data());
        gl.PixelStorei(GL_UNPACK_ALIGNMENT, 4);
        gl.GenerateMipmap(GL_TEXTURE_2D);
        uploadedInk = ink;
        inkUploaded = true;
    }

    const GpuMesh& meshFor(Shape shape) const {
        switch (shape) {
            case Shape::Box:
                return box;
            case Shape::Cylinder:
                return cylinder;
            case Shape::Sphere:
                return sphere;
            case Shape::Hair:
                return hair;
        }
        return box;
    }

    void drawMesh(const GpuMesh& mesh) {
        gl.BindVertexArray(mesh.vao);
        gl.DrawElements(GL_TRIANGLES, mesh.indexCount, GL_UNSIGNED_INT, nullptr);
    }

    // The key light's orthographic view over the arm, the board and the table round them.
    static Eigen::Matrix4f lightViewProjection() {
        const Eigen::Vector3d centre(150, 0, 60);
        const Eigen::Vector3d eye = centre + 900.0 * kKeyDirection.cast<double>();
        return orthographic(-330, 330, -330, 330, 300, 1600) *
               lookAt(eye, centre, Eigen::Vector3d::UnitZ());
    }

    void draw(const SceneState& state);
};

void SceneRenderer::Impl::draw(const SceneState& state) {
    checkOrbitView(state.view);
    if (state.width <= 0 || state.height <= 0) {
        throw InputError("render: the viewport " + std::to_string(state.width) + "×" +
                         std::to_string(state.height) + " px must be positive");
    }
    const SceneLayout layout = layoutScene(state);

    GLint previousFramebuffer = 0, previousProgram = 0, previousVao = 0, previousTexture = 0,
          previousActive = 0;
    GLint previousViewport[4] = {0, 0, 0, 0};
    gl.GetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &previousFramebuffer);
    gl.GetIntegerv(GL_CURRENT_PROGRAM, &previousProgram);
    gl.GetIntegerv(GL_VERTEX_ARRAY_BINDING, &previousVao);
    gl.GetIntegerv(GL_ACTIVE_TEXTURE, &previousActive);
    gl.GetIntegerv(GL_VIEWPORT, previousViewport);
    gl.ActiveTexture(GL_TEXTURE0);
    gl.GetIntegerv(GL_TEXTURE_BINDING_2D, &previousTexture);

    hair = upload(gl, layout.hairMesh, GL_STREAM_DRAW, hair);
    uploadInk(state.ink);

    gl.Disable(GL_BLEND);
    gl.Disable(GL_CULL_FACE);
    gl.Enable(GL_DEPTH_TEST);
    gl.DepthFunc(GL_LESS);
    gl.DepthMask(GL_TRUE);
    gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);

    // 1. The key light's depth, with a slope-scaled offset against shadow acne.
    const Eigen::Matrix4f light = lightViewProjection();
    gl.BindFramebuffer(GL_FRAMEBUFFER, shadowFramebuffer);
    gl.Viewport(0, 0, kShadowMapSize, kShadowMapSize);
    gl.ClearDepth(1.0);
    gl.Clear(GL_DEPTH_BUFFER_BIT);
    gl.Enable(GL_POLYGON_OFFSET_FILL);
    gl.PolygonOffset(1.5f, 2.0f);
    gl.UseProgram(shadow.id());
    shadow.set("uLightViewProjection", light);
    for (const ScenePart& part : layout.parts) {
        if (part.material.surface == Surface::Table) {
            continue;  // receives shadows only; nothing lies under it
        }
        shadow.set("uModel", part.model);
        drawMesh(meshFor(part.shape));
    }
    gl.Disable(GL_POLYGON_OFFSET_FILL);

    // 2. The backdrop, then the lit scene, into the caller's framebuffer.
    gl.BindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previousFramebuffer));
    gl.Viewport(0, 0, state.width, state.height);
    gl.ClearColor(kBackdropBottom.x(), kBackdropBottom.y(), kBackdropBottom.z(), 1.0f);
    gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    gl.Disable(GL_DEPTH_TEST);
    gl.DepthMask(GL_FALSE);
    gl.UseProgram(backdrop.id());
    backdrop.set("uTop", kBackdropTop);
    backdrop.set("uBottom", kBackdropBottom);
    gl.BindVertexArray(emptyVao);
    gl.DrawArrays(GL_TRIANGLES, 0, 3);
    gl.Enable(GL_DEPTH_TEST);
    gl.DepthMask(GL_TRUE);

    const double aspect = static_cast<double>(state.width) / static_cast<double>(state.height);
    const double nearPlane = std::max(5.0, 0.05 * state.view.distance);
    const Eigen::Matrix4f viewProjection =
        projectionMatrix(state.view, aspect, nearPlane, state.view.distance + 3000) *
        viewMatrix(state.view);
    gl.UseProgram(scene.id());
    scene.set("uViewProjection", viewProjection);
    scene.set("uLightViewProjection", light);
    scene.set("uEye", Eigen::Vector3f(eyePosition(state.view).cast<float>()));
    scene.set("uKeyDirection", kKeyDirection);
    scene.set("uKeyColor", kKeyColor);
    scene.set("uFillDirection", kFillDirection);
    scene.set("uFillColor", kFillColor);
    scene.set("uSkyColor", kSkyColor);
    scene.set("uGroundColor", kGroundColor);
    scene.set("uShadowTexel", 1.0f / static_cast<float>(kShadowMapSize));
    const Board& board = state.setup.board;
    const StrokeToBoard& mapping = state.setup.mapping;
    scene.set("uBoardFromWorld",
              Eigen::Matrix4f(board.robotFromBoard.inverse().matrix().cast<float>()));
    scene.set("uBoardSize",
              Eigen::Vector2f(static_cast<float>(board.width), static_cast<float>(board.height)));
    scene.set(
        "uGridBox",
        Eigen::Vector4f(static_cast<float>(mapping.originX), static_cast<float>(mapping.originY),
                        static_cast<float>(mapping.gamma), state.showGrid ? 1.0f : 0.0f));
    scene.set("uHairInk", Eigen::Vector2f(layout.hairInkStart, layout.hairInkFull));
    scene.set("uBaseCentre", Eigen::Vector3f(0, 0, static_cast<float>(layout.tableTop)));
    scene.set("uBaseRadius", 62.0f);
    gl.ActiveTexture(GL_TEXTURE0);
    gl.BindTexture(GL_TEXTURE_2D, shadowTexture);
    scene.set("uShadowMap", 0);
    gl.ActiveTexture(GL_TEXTURE1);
    gl.BindTexture(GL_TEXTURE_2D, inkTexture);
    scene.set("uInk", 1);
    for (const ScenePart& part : layout.parts) {
        const Material& m = part.material;
        scene.set("uModel", part.model);
        scene.set("uNormalMatrix", normalMatrix(part.model));
        scene.set("uColor", m.color);
        scene.set("uSecondColor", m.secondColor);
        scene.set("uSpecular", m.specular);
        scene.set("uShininess", m.shininess);
        scene.set("uSurface", static_cast<int>(m.surface));
        drawMesh(meshFor(part.shape));
    }

    gl.BindTexture(GL_TEXTURE_2D, 0);
    gl.ActiveTexture(GL_TEXTURE0);
    gl.BindTexture(GL_TEXTURE_2D, static_cast<GLuint>(previousTexture));
    gl.ActiveTexture(static_cast<GLenum>(previousActive));
    gl.BindVertexArray(static_cast<GLuint>(previousVao));
    gl.UseProgram(static_cast<GLuint>(previousProgram));
    gl.Viewport(previousViewport[0], previousViewport[1], previousViewport[2], previousViewport[3]);
}

SceneRenderer::SceneRenderer(const GlProcLoader& loader)
    : impl_(std::make_unique<Impl>(loadGlFunctions(loader))) {}

SceneRenderer::SceneRenderer(const GlFunctions& gl) : impl_(std::make_unique<Impl>(gl)) {}

SceneRenderer::~SceneRenderer() = default;

void SceneRenderer::draw(const SceneState& state) {
    impl_->draw(state);
}

std::string SceneRenderer::contextDescription() const {
    const auto text = [this](GLenum name) {
        const GLubyte* value = impl_->gl.GetString(name);
        return value != nullptr ? std::string(reinterpret_cast<const char*>(value)) : "?";
    };
    return text(GL_RENDERER) + ", OpenGL " + text(GL_VERSION);
}

}  // namespace calligraphy::render
