#pragma once
// The OpenGL entry points the render layer uses, loaded through the current backend's
// get-proc-address (OSMesa or EGL). Nothing calls a global gl* symbol: libOSMesa and glvnd's libGL
// both export them, and which one a direct call reaches would depend on link order.
#include <GL/glcorearb.h>

namespace arcsweep::render::detail {

#define ARCSWEEP_GL_FUNCTIONS(X)                                                   \
  X(PFNGLGETSTRINGPROC, GetString)                                                 \
  X(PFNGLGETINTEGERVPROC, GetIntegerv)                                             \
  X(PFNGLGETERRORPROC, GetError)                                                   \
  X(PFNGLVIEWPORTPROC, Viewport)                                                   \
  X(PFNGLCLEARCOLORPROC, ClearColor)                                               \
  X(PFNGLCLEARSTENCILPROC, ClearStencil)                                           \
  X(PFNGLCLEARPROC, Clear)                                                         \
  X(PFNGLENABLEPROC, Enable)                                                       \
  X(PFNGLDISABLEPROC, Disable)                                                     \
  X(PFNGLBLENDFUNCSEPARATEPROC, BlendFuncSeparate)                                 \
  X(PFNGLCOLORMASKPROC, ColorMask)                                                 \
  X(PFNGLSTENCILFUNCPROC, StencilFunc)                                             \
  X(PFNGLSTENCILOPPROC, StencilOp)                                                 \
  X(PFNGLSTENCILOPSEPARATEPROC, StencilOpSeparate)                                 \
  X(PFNGLSTENCILMASKPROC, StencilMask)                                             \
  X(PFNGLDRAWARRAYSPROC, DrawArrays)                                               \
  X(PFNGLFINISHPROC, Finish)                                                       \
  X(PFNGLREADPIXELSPROC, ReadPixels)                                               \
  X(PFNGLPIXELSTOREIPROC, PixelStorei)                                             \
  X(PFNGLGENFRAMEBUFFERSPROC, GenFramebuffers)                                     \
  X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer)                                     \
  X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, FramebufferRenderbuffer)                     \
  X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, CheckFramebufferStatus)                       \
  X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers)                               \
  X(PFNGLGENRENDERBUFFERSPROC, GenRenderbuffers)                                   \
  X(PFNGLBINDRENDERBUFFERPROC, BindRenderbuffer)                                   \
  X(PFNGLRENDERBUFFERSTORAGEMULTISAMPLEPROC, RenderbufferStorageMultisample)       \
  X(PFNGLDELETERENDERBUFFERSPROC, DeleteRenderbuffers)                             \
  X(PFNGLBLITFRAMEBUFFERPROC, BlitFramebuffer)                                     \
  X(PFNGLCREATESHADERPROC, CreateShader)                                           \
  X(PFNGLSHADERSOURCEPROC, ShaderSource)                                           \
  X(PFNGLCOMPILESHADERPROC, CompileShader)                                         \
  X(PFNGLGETSHADERIVPROC, GetShaderiv)                                             \
  X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog)                                   \
  X(PFNGLDELETESHADERPROC, DeleteShader)                                           \
  X(PFNGLCREATEPROGRAMPROC, CreateProgram)                                         \
  X(PFNGLATTACHSHADERPROC, AttachShader)                                           \
  X(PFNGLBINDATTRIBLOCATIONPROC, BindAttribLocation)                               \
  X(PFNGLLINKPROGRAMPROC, LinkProgram)                                             \
  X(PFNGLGETPROGRAMIVPROC, GetProgramiv)                                           \
  X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog)                                 \
  X(PFNGLUSEPROGRAMPROC, UseProgram)                                               \
  X(PFNGLDELETEPROGRAMPROC, DeleteProgram)                                         \
  X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation)                               \
  X(PFNGLUNIFORM4FPROC, Uniform4f)                                                 \
  X(PFNGLGENVERTEXARRAYSPROC, GenVertexArrays)                                     \
  X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray)                                     \
  X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays)                               \
  X(PFNGLGENBUFFERSPROC, GenBuffers)                                               \
  X(PFNGLBINDBUFFERPROC, BindBuffer)                                               \
  X(PFNGLBUFFERDATAPROC, BufferData)                                               \
  X(PFNGLDELETEBUFFERSPROC, DeleteBuffers)                                         \
  X(PFNGLVERTEXATTRIBPOINTERPROC, VertexAttribPointer)                             \
  X(PFNGLENABLEVERTEXATTRIBARRAYPROC, EnableVertexAttribArray)                     \
  X(PFNGLGENQUERIESPROC, GenQueries)                                               \
  X(PFNGLBEGINQUERYPROC, BeginQuery)                                               \
  X(PFNGLENDQUERYPROC, EndQuery)                                                   \
  X(PFNGLGETQUERYOBJECTUI64VPROC, GetQueryObjectui64v)                             \
  X(PFNGLDELETEQUERIESPROC, DeleteQueries)

struct Gl {
#define ARCSWEEP_GL_MEMBER(type, name) type name = nullptr;
  ARCSWEEP_GL_FUNCTIONS(ARCSWEEP_GL_MEMBER)
#undef ARCSWEEP_GL_MEMBER
};

/// A backend's lookup: the address of a GL function by its name, or null.
using ProcLookup = void* (*)(const char* name);

/// Fills every member through `lookup`; returns the name of the first one missing, or nullptr.
const char* load_gl(Gl& gl, ProcLookup lookup);

}  // namespace arcsweep::render::detail
