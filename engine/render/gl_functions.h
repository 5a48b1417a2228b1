// SPDX-License-Identifier: Apache-2.0
#pragma once

// The OpenGL 3.3 core entry points the renderer uses, as a table of function pointers loaded
// from whoever owns the context (Qt's QOpenGLContext::getProcAddress in the studio,
// OSMesaGetProcAddress headless).
//
// The rule: never call gl* by name. libOSMesa and the system libGL both export gl* symbols,
// and a binary that loads both (the studio: Qt links libGL, the engine links libOSMesa) would
// bind a by-name call to whichever library the dynamic linker saw first — drawing into the
// wrong context, or crashing. Every call goes through this table instead.
//
// Only the typedefs of <GL/glcorearb.h> are used (no prototypes). That header must not share a
// translation unit with <GL/gl.h> (which Qt's OpenGL headers pull in): Qt code should include
// render/scene_renderer.h, which only forward-declares GlFunctions, and keep this header out.

#include <GL/glcorearb.h>

#include "render/gl_proc_loader.h"

namespace calligraphy::render {

// X(type, name): the member `name` of type `type`, loaded from "gl" #name.
#define CALLIGRAPHY_GL_FUNCTIONS(X)                                            \
    X(PFNGLGETSTRINGPROC, GetString)                                           \
    X(PFNGLGETERRORPROC, GetError)                                             \
    X(PFNGLGETINTEGERVPROC, GetIntegerv)                                       \
    X(PFNGLENABLEPROC, Enable)                                                 \
    X(PFNGLDISABLEPROC, Disable)                                               \
    X(PFNGLISENABLEDPROC, IsEnabled)                                           \
    X(PFNGLVIEWPORTPROC, Viewport)                                             \
    X(PFNGLCLEARCOLORPROC, ClearColor)                                         \
    X(PFNGLCLEARDEPTHPROC, ClearDepth)                                         \
    X(PFNGLCLEARPROC, Clear)                                                   \
    X(PFNGLDEPTHFUNCPROC, DepthFunc)                                           \
    X(PFNGLDEPTHMASKPROC, DepthMask)                                           \
    X(PFNGLCOLORMASKPROC, ColorMask)                                           \
    X(PFNGLCULLFACEPROC, CullFace)                                             \
    X(PFNGLFRONTFACEPROC, FrontFace)                                           \
    X(PFNGLPOLYGONOFFSETPROC, PolygonOffset)                                   \
    X(PFNGLBLENDFUNCPROC, BlendFunc)                                           \
    X(PFNGLFINISHPROC, Finish)                                                 \
    X(PFNGLCREATESHADERPROC, CreateShader)                                     \
    X(PFNGLSHADERSOURCEPROC, ShaderSource)                                     \
    X(PFNGLCOMPILESHADERPROC, CompileShader)                                   \
    X(PFNGLGETSHADERIVPROC, GetShaderiv)                                       \
    X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog)                             \
    X(PFNGLDELETESHADERPROC, DeleteShader)                                     \
    X(PFNGLCREATEPROGRAMPROC, CreateProgram)                                   \
    X(PFNGLATTACHSHADERPROC, AttachShader)                                     \
    X(PFNGLBINDATTRIBLOCATIONPROC, BindAttribLocation)                         \
    X(PFNGLLINKPROGRAMPROC, LinkProgram)                                       \
    X(PFNGLGETPROGRAMIVPROC, GetProgramiv)                                     \
    X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog)                           \
    X(PFNGLDELETEPROGRAMPROC, DeleteProgram)                                   \
    X(PFNGLUSEPROGRAMPROC, UseProgram)                                         \
    X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation)                         \
    X(PFNGLUNIFORM1IPROC, Uniform1i)                                           \
    X(PFNGLUNIFORM1FPROC, Uniform1f)                                           \
    X(PFNGLUNIFORM2FPROC, Uniform2f)                                           \
    X(PFNGLUNIFORM3FVPROC, Uniform3fv)                                         \
    X(PFNGLUNIFORM4FVPROC, Uniform4fv)                                         \
    X(PFNGLUNIFORMMATRIX3FVPROC, UniformMatrix3fv)                             \
    X(PFNGLUNIFORMMATRIX4FVPROC, UniformMatrix4fv)                             \
    X(PFNGLGENVERTEXARRAYSPROC, GenVertexArrays)                               \
    X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray)                               \
    X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays)                         \
    X(PFNGLGENBUFFERSPROC, GenBuffers)                                         \
    X(PFNGLBINDBUFFERPROC, BindBuffer)                                         \
    X(PFNGLBUFFERDATAPROC, BufferData)                                         \
    X(PFNGLDELETEBUFFERSPROC, DeleteBuffers)                                   \
    X(PFNGLVERTEXATTRIBPOINTERPROC, VertexAttribPointer)                       \
    X(PFNGLENABLEVERTEXATTRIBARRAYPROC, EnableVertexAttribArray)               \
    X(PFNGLDRAWELEMENTSPROC, DrawElements)                                     \
    X(PFNGLDRAWARRAYSPROC, DrawArrays)                                         \
    X(PFNGLGENTEXTURESPROC, GenTextures)                                       \
    X(PFNGLBINDTEXTUREPROC, BindTexture)                                       \
    X(PFNGLACTIVETEXTUREPROC, ActiveTexture)                                   \
    X(PFNGLTEXIMAGE2DPROC, TexImage2D)                                         \
    X(PFNGLTEXPARAMETERIPROC, TexParameteri)                                   \
    X(PFNGLGENERATEMIPMAPPROC, GenerateMipmap)                                 \
    X(PFNGLDELETETEXTURESPROC, DeleteTextures)                                 \
    X(PFNGLPIXELSTOREIPROC, PixelStorei)                                       \
    X(PFNGLGENFRAMEBUFFERSPROC, GenFramebuffers)                               \
    X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer)                               \
    X(PFNGLFRAMEBUFFERTEXTURE2DPROC, FramebufferTexture2D)                     \
    X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, FramebufferRenderbuffer)               \
    X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, CheckFramebufferStatus)                 \
    X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers)                         \
    X(PFNGLGENRENDERBUFFERSPROC, GenRenderbuffers)                             \
    X(PFNGLBINDRENDERBUFFERPROC, BindRenderbuffer)                             \
    X(PFNGLRENDERBUFFERSTORAGEPROC, RenderbufferStorage)                       \
    X(PFNGLRENDERBUFFERSTORAGEMULTISAMPLEPROC, RenderbufferStorageMultisample) \
    X(PFNGLDELETERENDERBUFFERSPROC, DeleteRenderbuffers)                       \
    X(PFNGLBLITFRAMEBUFFERPROC, BlitFramebuffer)                               \
    X(PFNGLDRAWBUFFERPROC, DrawBuffer)                                         \
    X(PFNGLREADBUFFERPROC, ReadBuffer)                                         \
    X(PFNGLREADPIXELSPROC, ReadPixels)

/// The table. Members are named after the entry point without its "gl" prefix
/// (gl.CreateShader for glCreateShader); every one is non-null once loadGlFunctions returns.
struct GlFunctions {
#define CALLIGRAPHY_GL_MEMBER(type, name) type name = nullptr;
    CALLIGRAPHY_GL_FUNCTIONS(CALLIGRAPHY_GL_MEMBER)
#undef CALLIGRAPHY_GL_MEMBER
};

/// Loads every entry point through `loader` (a context must be current where the platform
/// requires it, as WGL does). Throws GlError listing every name the loader did not give.
GlFunctions loadGlFunctions(const GlProcLoader& loader);

}  // namespace calligraphy::render
