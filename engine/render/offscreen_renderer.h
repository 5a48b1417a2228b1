// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <memory>
#include <string>

#include "core/color_image.h"
#include "render/scene_state.h"

namespace calligraphy::render {

/// Headless rendering: owns an OSMesa OpenGL 3.3 core-profile context (Mesa's llvmpipe, on the
/// CPU; no display needed), a 4× multisampled framebuffer resolved with glBlitFramebuffer,
/// and a SceneRenderer, and turns SceneStates into RGB images.
///
/// Threads: each object has its own context, made current on the calling thread at every
/// render(), so objects may be used on different threads at once (one context per thread);
/// one object must not be used by two threads at the same time. Creating one compiles the
/// shaders with LLVM (~0.3 s of CPU), and its framebuffers take ~40 MB at 1280×720: keep one
/// for a run of frames (a video, the classes of a run) rather than one per frame.
class OffscreenRenderer {
  public:
    /// Creates the context; GlError when OSMesa cannot give a 3.3 core context, or a
    /// framebuffer or shader fails. `samples` (1 = no multisampling) is capped at what the
    /// driver offers (llvmpipe: 4).
    explicit OffscreenRenderer(int samples = 4);
    ~OffscreenRenderer();
    OffscreenRenderer(const OffscreenRenderer&) = delete;
    OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

    /// Draws `state` at state.width × state.height (the framebuffers follow the size) and
    /// reads it back: row 0 at the top. InputError for a bad view or a size outside
    /// 1…8192 px.
    ColorImage render(const SceneState& state);

    /// The samples per pixel in use after the cap.
    int samples() const;
    /// "llvmpipe (LLVM 15.0.6, 256 bits), OpenGL 4.5 (Core Profile) Mesa 22.3.6".
    std::string contextDescription() const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace calligraphy::render
