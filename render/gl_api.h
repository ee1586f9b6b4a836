#pragma once
// Internal to render/: the OpenGL 3.3 core functions the scene drawer uses, as a table of
// pointers filled from a backend's GetProcAddress (OSMesaGetProcAddress today,
// eglGetProcAddress for an EGL backend), so that the drawing code does not depend on
// which library provides GL. Include only from render/*.cpp.

#include <string>

#include <GL/glcorearb.h>

namespace nudge::render {

#define NUDGE_GL_FUNCTIONS(X)                                    \
  X(PFNGLGETSTRINGPROC, GetString)                               \
  X(PFNGLGETINTEGERVPROC, GetIntegerv)                           \
  X(PFNGLGETERRORPROC, GetError)                                 \
  X(PFNGLVIEWPORTPROC, Viewport)                                 \
  X(PFNGLCLEARCOLORPROC, ClearColor)                             \
  X(PFNGLCLEARPROC, Clear)                                       \
  X(PFNGLENABLEPROC, Enable)                                     \
  X(PFNGLDISABLEPROC, Disable)                                   \
  X(PFNGLDEPTHMASKPROC, DepthMask)                               \
  X(PFNGLDEPTHFUNCPROC, DepthFunc)                               \
  X(PFNGLBLENDFUNCPROC, BlendFunc)                               \
  X(PFNGLCULLFACEPROC, CullFace)                                 \
  X(PFNGLDRAWARRAYSPROC, DrawArrays)                             \
  X(PFNGLREADPIXELSPROC, ReadPixels)                             \
  X(PFNGLPIXELSTOREIPROC, PixelStorei)                           \
  X(PFNGLFINISHPROC, Finish)                                     \
  X(PFNGLREADBUFFERPROC, ReadBuffer)                             \
  X(PFNGLCREATESHADERPROC, CreateShader)                         \
  X(PFNGLSHADERSOURCEPROC, ShaderSource)                         \
  X(PFNGLCOMPILESHADERPROC, CompileShader)                       \
  X(PFNGLGETSHADERIVPROC, GetShaderiv)                           \
  X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog)                 \
  X(PFNGLDELETESHADERPROC, DeleteShader)                         \
  X(PFNGLCREATEPROGRAMPROC, CreateProgram)                       \
  X(PFNGLATTACHSHADERPROC, AttachShader)                         \
  X(PFNGLLINKPROGRAMPROC, LinkProgram)                           \
  X(PFNGLGETPROGRAMIVPROC, GetProgramiv)                         \
  X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog)               \
  X(PFNGLDELETEPROGRAMPROC, DeleteProgram)                       \
  X(PFNGLUSEPROGRAMPROC, UseProgram)                             \
  X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation)             \
  X(PFNGLUNIFORMMATRIX4FVPROC, UniformMatrix4fv)                 \
  X(PFNGLUNIFORM4FPROC, Uniform4f)                               \
  X(PFNGLUNIFORM1IPROC, Uniform1i)                               \
  X(PFNGLUNIFORM3FPROC, Uniform3f)                               \
  X(PFNGLGENVERTEXARRAYSPROC, GenVertexArrays)                   \
  X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray)                   \
  X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays)             \
  X(PFNGLGENBUFFERSPROC, GenBuffers)                             \
  X(PFNGLBINDBUFFERPROC, BindBuffer)                             \
  X(PFNGLBUFFERDATAPROC, BufferData)                             \
  X(PFNGLDELETEBUFFERSPROC, DeleteBuffers)                       \
  X(PFNGLENABLEVERTEXATTRIBARRAYPROC, EnableVertexAttribArray)   \
  X(PFNGLVERTEXATTRIBPOINTERPROC, VertexAttribPointer)           \
  X(PFNGLGENFRAMEBUFFERSPROC, GenFramebuffers)                   \
  X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer)                   \
  X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers)             \
  X(PFNGLGENRENDERBUFFERSPROC, GenRenderbuffers)                 \
  X(PFNGLBINDRENDERBUFFERPROC, BindRenderbuffer)                 \
  X(PFNGLDELETERENDERBUFFERSPROC, DeleteRenderbuffers)           \
  X(PFNGLRENDERBUFFERSTORAGEPROC, RenderbufferStorage)           \
  X(PFNGLRENDERBUFFERSTORAGEMULTISAMPLEPROC, RenderbufferStorageMultisample) \
  X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, FramebufferRenderbuffer)   \
  X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, CheckFramebufferStatus)     \
  X(PFNGLBLITFRAMEBUFFERPROC, BlitFramebuffer)

struct GlApi {
#define NUDGE_GL_MEMBER(type, name) type name = nullptr;
  NUDGE_GL_FUNCTIONS(NUDGE_GL_MEMBER)
#undef NUDGE_GL_MEMBER
};

/// Looks every function up with `get_proc` ("glGetString", ...). Returns the name of the
/// first one missing, or an empty string when all were found.
using GetProcFunction = void (*(*)(const char*))();
std::string LoadGlApi(GetProcFunction get_proc, GlApi* api);

}  // namespace nudge::render
