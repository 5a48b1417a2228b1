// SPDX-License-Identifier: Apache-2.0
#include "render/offscreen_renderer.h"

#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

#include "core/errors.h"
#include "render/gl_functions.h"
#include "render/headless_context.h"
#include "render/scene_renderer.h"

namespace calligraphy::render {

namespace {
constexpr int kMaxSize = 8192;
}

struct OffscreenRenderer::Impl {
    HeadlessContext context;  // first in, last out: everything below needs it
    GlFunctions gl;
    std::unique_ptr<SceneRenderer> renderer;
    int samples = 1;
    int width = 0, height = 0;
    GLuint multisampleFramebuffer = 0, multisampleColor = 0, multisampleDepth = 0;
    GLuint resolveFramebuffer = 0, resolveColor = 0;
    std::vector<std::uint8_t> rgba;  // the readback

    explicit Impl(int requestedSamples) {
        context.makeCurrent();
        gl = loadGlFunctions(HeadlessContext::procAddress);
        GLint maxSamples = 1;
        gl.GetIntegerv(GL_MAX_SAMPLES, &maxSamples);
        samples = std::clamp(requestedSamples, 1, std::max(1, maxSamples));
        renderer = std::make_unique<SceneRenderer>(gl);
    }

    ~Impl() {
        // GL objects are freed with their context current; nothing here may throw.
        if (context.tryMakeCurrent()) {
            renderer.reset();
            releaseFramebuffers();
        }
    }

    void releaseFramebuffers() {
        if (multisampleFramebuffer == 0) {
            return;
        }
        gl.DeleteFramebuffers(1, &multisampleFramebuffer);
        gl.DeleteFramebuffers(1, &resolveFramebuffer);
        gl.DeleteRenderbuffers(1, &multisampleColor);
        gl.DeleteRenderbuffers(1, &multisampleDepth);
        gl.DeleteRenderbuffers(1, &resolveColor);
        multisampleFramebuffer = resolveFramebuffer = multisampleColor = multisampleDepth =
            resolveColor = 0;
        width = height = 0;
    }

    void checkComplete(const char* which) {
        const GLenum status = gl.CheckFramebufferStatus(GL_FRAMEBUFFER);
        if (status != GL_FRAMEBUFFER_COMPLETE) {
            throw GlError(std::string("OpenGL: the ") + which +
                          " framebuffer is incomplete (status " + std::to_string(status) + ")");
        }
    }

    GLuint colorAndDepth(int w, int h, int count, GLuint& color, GLuint* depth) {
        gl.GenRenderbuffers(1, &color);
        gl.BindRenderbuffer(GL_RENDERBUFFER, color);
        gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, count, GL_RGBA8, w, h);
        GLuint framebuffer = 0;
        gl.GenFramebuffers(1, &framebuffer);
        gl.BindFramebuffer(GL_FRAMEBUFFER, framebuffer);
        gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color);
        if (depth != nullptr) {
            gl.GenRenderbuffers(1, depth);
            gl.BindRenderbuffer(GL_RENDERBUFFER, *depth);
            gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, count, GL_DEPTH_COMPONENT24, w, h);
            gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER,
                                       *depth);
        }
        return framebuffer;
    }

    void ensureFramebuffers(int w, int h) {
        if (w == width && h == height) {
            return;
        }
        releaseFramebuffers();
        // 0 samples is a plain renderbuffer: the resolve target, or the scene without MSAA.
        const int count = samples > 1 ? samples : 0;
        multisampleFramebuffer = colorAndDepth(w, h, count, multisampleColor, &multisampleDepth);
        checkComplete("scene");
        resolveFramebuffer = colorAndDepth(w, h, 0, resolveColor, nullptr);
        checkComplete("resolve");
        width = w;
        height = h;
    }

    ColorImage render(const SceneState& state) {
        if (state.width < 1 || state.height < 1 || state.width > kMaxSize ||
            state.height > kMaxSize) {
            throw InputError("render: the size " + std::to_string(state.width) + "×" +
                             std::to_string(state.height) + " px is outside 1…" +
                             std::to_string(kMaxSize) + " px");
        }
        checkOrbitView(state.view);
        context.makeCurrent();
        ensureFramebuffers(state.width, state.height);
        gl.BindFramebuffer(GL_FRAMEBUFFER, multisampleFramebuffer);
        renderer->draw(state);
        // Resolve the samples (glBlitFramebuffer averages them), then read back.
        gl.BindFramebuffer(GL_READ_FRAMEBUFFER, multisampleFramebuffer);
        gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, resolveFramebuffer);
        gl.BlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT,
                           GL_NEAREST);
        gl.BindFramebuffer(GL_READ_FRAMEBUFFER, resolveFramebuffer);
        // Kept across frames: a fresh multi-megabyte buffer is a fresh mapping, and its page
        // faults cost more than the copy on these virtual machines.
        rgba.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
        gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
        gl.ReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
        gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
        const GLenum error = gl.GetError();
        if (error != GL_NO_ERROR) {
            std::ostringstream message;
            message << "OpenGL: error 0x" << std::hex << error << " while rendering";
            throw GlError(message.str());
        }
        // GL's rows run bottom-up; images run top-down.
        ColorImage image(width, height);
        for (int y = 0; y < height; ++y) {
            const std::uint8_t* source =
                rgba.data() + static_cast<std::size_t>(height - 1 - y) * width * 4;
            std::uint8_t* target = image.pixels.data() + image.offset(0, y);
            for (int x = 0; x < width; ++x) {
                target[3 * x] = source[4 * x];
                target[3 * x + 1] = source[4 * x + 1];
                target[3 * x + 2] = source[4 * x + 2];
            }
        }
        return image;
    }
};

OffscreenRenderer::OffscreenRenderer(int samples) : impl_(std::make_unique<Impl>(samples)) {}

OffscreenRenderer::~OffscreenRenderer() = default;

ColorImage OffscreenRenderer::render(const SceneState& state) {
    return impl_->render(state);
}

int OffscreenRenderer::samples() const {
    return impl_->samples;
}

std::string OffscreenRenderer::contextDescription() const {
    impl_->context.makeCurrent();
    return impl_->renderer->contextDescription();
}

}  // namespace calligraphy::render
