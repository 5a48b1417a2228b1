// SPDX-License-Identifier: Apache-2.0
#include "render/gl_program.h"

#include <vector>

namespace calligraphy::render {

namespace {

std::string shaderLog(const GlFunctions& gl, GLuint shader) {
    GLint length = 0;
    gl.GetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
    std::vector<char> log(static_cast<std::size_t>(std::max(length, 1)), '\0');
    gl.GetShaderInfoLog(shader, length, nullptr, log.data());
    return log.data();
}

GLuint compile(const GlFunctions& gl, GLenum kind, const char* source, const std::string& name) {
    const GLuint shader = gl.CreateShader(kind);
    gl.ShaderSource(shader, 1, &source, nullptr);
    gl.CompileShader(shader);
    GLint ok = GL_FALSE;
    gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (ok != GL_TRUE) {
        const std::string log = shaderLog(gl, shader);
        gl.DeleteShader(shader);
        throw GlError("OpenGL: the " + name + (kind == GL_VERTEX_SHADER ? " vertex" : " fragment") +
                      " shader does not compile: " + log);
    }
    return shader;
}

}  // namespace

GlProgram::GlProgram(const GlFunctions& gl, const std::string& name, const char* vertexSource,
                     const char* fragmentSource)
    : gl_(gl) {
    const GLuint vertex = compile(gl, GL_VERTEX_SHADER, vertexSource, name);
    GLuint fragment = 0;
    try {
        fragment = compile(gl, GL_FRAGMENT_SHADER, fragmentSource, name);
    } catch (...) {
        gl.DeleteShader(vertex);
        throw;
    }
    program_ = gl.CreateProgram();
    gl.AttachShader(program_, vertex);
    gl.AttachShader(program_, fragment);
    gl.LinkProgram(program_);
    gl.DeleteShader(vertex);
    gl.DeleteShader(fragment);
    GLint ok = GL_FALSE;
    gl.GetProgramiv(program_, GL_LINK_STATUS, &ok);
    if (ok != GL_TRUE) {
        GLint length = 0;
        gl.GetProgramiv(program_, GL_INFO_LOG_LENGTH, &length);
        std::vector<char> log(static_cast<std::size_t>(std::max(length, 1)), '\0');
        gl.GetProgramInfoLog(program_, length, nullptr, log.data());
        gl.DeleteProgram(program_);
        throw GlError("OpenGL: the " + name + " program does not link: " + log.data());
    }
}

GlProgram::~GlProgram() {
    gl_.DeleteProgram(program_);
}

GLint GlProgram::location(const char* uniform) {
    const auto found = locations_.find(uniform);
    if (found != locations_.end()) {
        return found->second;
    }
    const GLint where = gl_.GetUniformLocation(program_, uniform);
    locations_.emplace(uniform, where);
    return where;
}

void GlProgram::set(const char* uniform, int value) {
    gl_.Uniform1i(location(uniform), value);
}
void GlProgram::set(const char* uniform, float value) {
    gl_.Uniform1f(location(uniform), value);
}
void GlProgram::set(const char* uniform, const Eigen::Vector2f& value) {
    gl_.Uniform2f(location(uniform), value.x(), value.y());
}
void GlProgram::set(const char* uniform, const Eigen::Vector3f& value) {
    gl_.Uniform3fv(location(uniform), 1, value.data());
}
void GlProgram::set(const char* uniform, const Eigen::Vector4f& value) {
    gl_.Uniform4fv(location(uniform), 1, value.data());
}
// Eigen is column-major by default, as GL expects (transpose = GL_FALSE).
void GlProgram::set(const char* uniform, const Eigen::Matrix3f& value) {
    gl_.UniformMatrix3fv(location(uniform), 1, GL_FALSE, value.data());
}
void GlProgram::set(const char* uniform, const Eigen::Matrix4f& value) {
    gl_.UniformMatrix4fv(location(uniform), 1, GL_FALSE, value.data());
}

}  // namespace calligraphy::render
