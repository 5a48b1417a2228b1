// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <memory>

#include "render/gl_proc_loader.h"
#include "render/scene_state.h"

namespace calligraphy::render {

struct GlFunctions;

/// Draws a SceneState with OpenGL 3.3 core (GLSL 330) into the framebuffer bound when draw()
/// is called: what the studio's QOpenGLWidget calls in paintGL (bound to
/// defaultFramebufferObject()) and what OffscreenRenderer calls headless. The renderer never
/// knows who made the context; it calls GL only through its GlFunctions table.
///
/// Contract:
/// - Construct, draw and destroy with the same context current on the calling thread (Qt:
///   in initializeGL / paintGL, and on QOpenGLContext::aboutToBeDestroyed after makeCurrent —
///   GL objects are freed in the destructor). Not thread-safe; one renderer per context.
/// - draw() sets the state it needs (depth test, viewport = state.width × state.height,
///   blending off, culling off) and restores the framebuffer binding, the viewport and the
///   bound program, VAO and texture unit 0 it found; other state is left as draw() sets it.
/// - Anti-aliasing is the framebuffer's: draw into a multisampled one (Qt: QSurfaceFormat
///   setSamples(4); OffscreenRenderer uses a 4× MSAA FBO).
/// - The key light's shadow is rendered into the renderer's own depth texture first (a second
///   framebuffer, 1024²), then the scene with soft percentage-closer-filtered shadows,
///   hemisphere ambient light, a key and a fill light.
class SceneRenderer {
  public:
    /// Loads the table through `loader` (GlError naming any missing entry point), compiles the
    /// shaders and creates the meshes (GlError with the driver's log when one fails).
    explicit SceneRenderer(const GlProcLoader& loader);
    explicit SceneRenderer(const GlFunctions& gl);
    ~SceneRenderer();
    SceneRenderer(const SceneRenderer&) = delete;
    SceneRenderer& operator=(const SceneRenderer&) = delete;

    /// Draws one frame. InputError for a view that cannot be drawn (checkOrbitView) or a
    /// viewport that is not positive.
    void draw(const SceneState& state);

    /// GL_RENDERER and GL_VERSION of the context, for logs ("llvmpipe …, 4.5 (Core Profile)").
    std::string contextDescription() const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace calligraphy::render
