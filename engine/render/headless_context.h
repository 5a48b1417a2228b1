// SPDX-License-Identifier: Apache-2.0
#pragma once

// Private to engine/render: an OpenGL 3.3 core context with no window, for OffscreenRenderer.
// Its one backend is OSMesa (headless_context_osmesa.cpp, the only file that includes
// <GL/osmesa.h>, which drags in <GL/gl.h> and so must stay apart from <GL/glcorearb.h>).

#include <memory>
#include <vector>

namespace calligraphy::render {

class HeadlessContext {
  public:
    /// GlError when no 3.3 core-profile context can be created.
    HeadlessContext();
    ~HeadlessContext();
    HeadlessContext(const HeadlessContext&) = delete;
    HeadlessContext& operator=(const HeadlessContext&) = delete;

    /// Makes the context current on the calling thread; GlError when it cannot.
    void makeCurrent();
    /// The same, for destructors: false instead of throwing.
    bool tryMakeCurrent() noexcept;

    /// The context's GetProcAddress (valid for any thread once the context exists).
    static void* procAddress(const char* name);

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace calligraphy::render
