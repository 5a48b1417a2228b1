// SPDX-License-Identifier: Apache-2.0
#pragma once

// What a context's owner hands the renderer, free of any GL header (Qt code may include it).

#include <functional>
#include <stdexcept>
#include <string>

namespace calligraphy::render {

/// Looks up one entry point by its full name ("glCreateShader"); null when there is none.
/// In Qt: [ctx](const char* n) { return reinterpret_cast<void*>(ctx->getProcAddress(n)); }.
using GlProcLoader = std::function<void*(const char* name)>;

/// A GL context that cannot do what the renderer needs (a missing entry point, a shader that
/// does not compile, an incomplete framebuffer, no OSMesa). Not bad user input: an internal
/// failure (the batch command line exits 1 with this message).
class GlError : public std::runtime_error {
  public:
    explicit GlError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace calligraphy::render
