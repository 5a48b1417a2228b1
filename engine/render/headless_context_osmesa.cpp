// SPDX-License-Identifier: Apache-2.0
// The headless backend: an OSMesa (Mesa llvmpipe, CPU) OpenGL 3.3 core-profile context.

#include <GL/osmesa.h>

#include "render/gl_proc_loader.h"
#include "render/headless_context.h"

namespace calligraphy::render {

struct HeadlessContext::Impl {
    OSMesaContext context = nullptr;
    // OSMesa renders the default framebuffer into a buffer of ours; OffscreenRenderer draws into
    // its own framebuffer objects, so a token 4 × 4 one is enough to make the context current.
    unsigned char buffer[4 * 4 * 4] = {};
};

HeadlessContext::HeadlessContext() : impl_(std::make_unique<Impl>()) {
    const int attributes[] = {OSMESA_FORMAT,
                              OSMESA_RGBA,
                              OSMESA_DEPTH_BITS,
                              24,
                              OSMESA_STENCIL_BITS,
                              0,
                              OSMESA_ACCUM_BITS,
                              0,
                              OSMESA_PROFILE,
                              OSMESA_CORE_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION,
                              3,
                              OSMESA_CONTEXT_MINOR_VERSION,
                              3,
                              0};
    impl_->context = OSMesaCreateContextAttribs(attributes, nullptr);
    if (impl_->context == nullptr) {
        throw GlError(
            "OSMesa: cannot create an OpenGL 3.3 core-profile context (libOSMesa from Mesa ≥ 12 "
            "with llvmpipe is needed)");
    }
}

HeadlessContext::~HeadlessContext() {
    if (OSMesaGetCurrentContext() == impl_->context) {
        OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    }
    OSMesaDestroyContext(impl_->context);
}

bool HeadlessContext::tryMakeCurrent() noexcept {
    return OSMesaMakeCurrent(impl_->context, impl_->buffer, GL_UNSIGNED_BYTE, 4, 4) == GL_TRUE;
}

void HeadlessContext::makeCurrent() {
    if (!tryMakeCurrent()) {
        throw GlError("OSMesa: cannot make the context current");
    }
}

void* HeadlessContext::procAddress(const char* name) {
    // A function pointer returned as the data pointer GlProcLoader deals in (POSIX allows it).
    return reinterpret_cast<void*>(OSMesaGetProcAddress(name));
}

}  // namespace calligraphy::render
