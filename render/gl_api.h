#pragma once
// The OpenGL 3.3 core entry points the renderer uses, loaded from a GlContext (no link-time GL
// dependency in the drawing code, so any context implementation can serve them).

#include <GL/glcorearb.h>

#include "render/gl_context.h"

namespace slidelab::render {

#define SLIDELAB_GL_FUNCTIONS(X)                                                   \
  X(PFNGLGETSTRINGPROC, GetString)                                                 \
  X(PFNGLGETERRORPROC, GetError)                                                   \
  X(PFNGLGETINTEGERVPROC, GetIntegerv)                                             \
  X(PFNGLVIEWPORTPROC, Viewport)                                                   \
  X(PFNGLSCISSORPROC, Scissor)                                                     \
  X(PFNGLCLEARPROC, Clear)                                                         \
  X(PFNGLCLEARCOLORPROC, ClearColor)                                               \
  X(PFNGLENABLEPROC, Enable)                                                       \
  X(PFNGLDISABLEPROC, Disable)                                                     \
  X(PFNGLBLENDFUNCPROC, BlendFunc)                                                 \
  X(PFNGLDEPTHFUNCPROC, DepthFunc)                                                 \
  X(PFNGLDEPTHMASKPROC, DepthMask)                                                 \
  X(PFNGLPIXELSTOREIPROC, PixelStorei)                                             \
  X(PFNGLREADPIXELSPROC, ReadPixels)                                               \
  X(PFNGLFINISHPROC, Finish)                                                       \
  X(PFNGLGENFRAMEBUFFERSPROC, GenFramebuffers)                                     \
  X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers)                               \
  X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer)                                     \
  X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, FramebufferRenderbuffer)                     \
  X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, CheckFramebufferStatus)                       \
  X(PFNGLBLITFRAMEBUFFERPROC, BlitFramebuffer)                                     \
  X(PFNGLGENRENDERBUFFERSPROC, GenRenderbuffers)                                   \
  X(PFNGLDELETERENDERBUFFERSPROC, DeleteRenderbuffers)                             \
  X(PFNGLBINDRENDERBUFFERPROC, BindRenderbuffer)                                   \
  X(PFNGLRENDERBUFFERSTORAGEPROC, RenderbufferStorage)                             \
  X(PFNGLRENDERBUFFERSTORAGEMULTISAMPLEPROC, RenderbufferStorageMultisample)       \
  X(PFNGLCREATESHADERPROC, CreateShader)                                           \
  X(PFNGLDELETESHADERPROC, DeleteShader)                                           \
  X(PFNGLSHADERSOURCEPROC, ShaderSource)                                           \
  X(PFNGLCOMPILESHADERPROC, CompileShader)                                         \
  X(PFNGLGETSHADERIVPROC, GetShaderiv)                                             \
  X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog)                                   \
  X(PFNGLCREATEPROGRAMPROC, CreateProgram)                                         \
  X(PFNGLDELETEPROGRAMPROC, DeleteProgram)                                         \
  X(PFNGLATTACHSHADERPROC, AttachShader)                                           \
  X(PFNGLBINDATTRIBLOCATIONPROC, BindAttribLocation)                               \
  X(PFNGLLINKPROGRAMPROC, LinkProgram)                                             \
  X(PFNGLGETPROGRAMIVPROC, GetProgramiv)                                           \
  X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog)                                 \
  X(PFNGLUSEPROGRAMPROC, UseProgram)                                               \
  X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation)                               \
  X(PFNGLUNIFORM1IPROC, Uniform1i)                                                 \
  X(PFNGLUNIFORM1FPROC, Uniform1f)                                                 \
  X(PFNGLUNIFORM2FPROC, Uniform2f)                                                 \
  X(PFNGLUNIFORM3FPROC, Uniform3f)                                                 \
  X(PFNGLUNIFORM4FPROC, Uniform4f)                                                 \
  X(PFNGLUNIFORMMATRIX4FVPROC, UniformMatrix4fv)                                   \
  X(PFNGLGENVERTEXARRAYSPROC, GenVertexArrays)                                     \
  X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays)                               \
  X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray)                                     \
  X(PFNGLGENBUFFERSPROC, GenBuffers)                                               \
  X(PFNGLDELETEBUFFERSPROC, DeleteBuffers)                                         \
  X(PFNGLBINDBUFFERPROC, BindBuffer)                                               \
  X(PFNGLBUFFERDATAPROC, BufferData)                                               \
  X(PFNGLVERTEXATTRIBPOINTERPROC, VertexAttribPointer)                             \
  X(PFNGLENABLEVERTEXATTRIBARRAYPROC, EnableVertexAttribArray)                     \
  X(PFNGLDRAWARRAYSPROC, DrawArrays)                                               \
  X(PFNGLGENTEXTURESPROC, GenTextures)                                             \
  X(PFNGLDELETETEXTURESPROC, DeleteTextures)                                       \
  X(PFNGLBINDTEXTUREPROC, BindTexture)                                             \
  X(PFNGLACTIVETEXTUREPROC, ActiveTexture)                                         \
  X(PFNGLTEXIMAGE2DPROC, TexImage2D)                                               \
  X(PFNGLTEXPARAMETERIPROC, TexParameteri)

struct GlApi {
#define SLIDELAB_GL_DECLARE(type, name) type name = nullptr;
  SLIDELAB_GL_FUNCTIONS(SLIDELAB_GL_DECLARE)
#undef SLIDELAB_GL_DECLARE
};

// Loads every entry point; throws RenderEnvironmentError naming the first one the context lacks.
GlApi LoadGlApi(const GlContext& context);

// Throws std::runtime_error "GL error 0x.... after WHAT" when glGetError reports one.
void CheckGlError(const GlApi& gl, const char* what);

}  // namespace slidelab::render
