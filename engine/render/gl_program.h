// SPDX-License-Identifier: Apache-2.0
#pragma once

// Private to engine/render: a linked GLSL program with its uniform locations cached.

#include <string>
#include <unordered_map>

#include <Eigen/Core>

#include "render/gl_functions.h"

namespace calligraphy::render {

class GlProgram {
  public:
    /// Compiles and links; GlError with the driver's log naming `name` when either fails.
    GlProgram(const GlFunctions& gl, const std::string& name, const char* vertexSource,
              const char* fragmentSource);
    ~GlProgram();
    GlProgram(const GlProgram&) = delete;
    GlProgram& operator=(const GlProgram&) = delete;

    GLuint id() const { return program_; }
    /// −1 for a uniform the compiler removed (setting it is then a no-op, as in GL).
    GLint location(const char* uniform);

    void set(const char* uniform, int value);
    void set(const char* uniform, float value);
    void set(const char* uniform, const Eigen::Vector2f& value);
    void set(const char* uniform, const Eigen::Vector3f& value);
    void set(const char* uniform, const Eigen::Vector4f& value);
    void set(const char* uniform, const Eigen::Matrix3f& value);
    void set(const char* uniform, const Eigen::Matrix4f& value);

  private:
    const GlFunctions& gl_;
    GLuint program_ = 0;
    std::unordered_map<std::string, GLint> locations_;
};

}  // namespace calligraphy::render
