// SPDX-License-Identifier: Apache-2.0
#include "render/gl_functions.h"

#include <vector>

namespace calligraphy::render {

GlFunctions loadGlFunctions(const GlProcLoader& loader) {
    if (!loader) {
        throw GlError("OpenGL: no function loader was given");
    }
    GlFunctions gl;
    std::vector<std::string> missing;
    // A data pointer to a function pointer is conditionally supported in C++, but it is what
    // every GetProcAddress returns (POSIX and Qt guarantee it works).
#define CALLIGRAPHY_GL_LOAD(type, name)                   \
    gl.name = reinterpret_cast<type>(loader("gl" #name)); \
    if (gl.name == nullptr) {                             \
        missing.push_back("gl" #name);                    \
    }
    CALLIGRAPHY_GL_FUNCTIONS(CALLIGRAPHY_GL_LOAD)
#undef CALLIGRAPHY_GL_LOAD
    if (!missing.empty()) {
        std::string names;
        for (const std::string& name : missing) {
            names += (names.empty() ? "" : ", ") + name;
        }
        throw GlError("OpenGL: the context does not provide " + names +
                      " (the 3D renderer needs OpenGL 3.3 core)");
    }
    return gl;
}

}  // namespace calligraphy::render
