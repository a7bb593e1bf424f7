#include "render/gl_api.h"

#include <cstdio>
#include <stdexcept>
#include <string>

#include "render/render_error.h"

namespace slidelab::render {

GlApi LoadGlApi(const GlContext& context) {
  GlApi gl;
#define SLIDELAB_GL_LOAD(type, name)                                                                   \
  gl.name = reinterpret_cast<type>(context.ProcAddress("gl" #name));                                  \
  if (!gl.name) {                                                                                      \
    throw RenderEnvironmentError("the OpenGL context (" + context.description() + ") has no gl" #name \
                                 ", which the renderer needs (OpenGL 3.3 core)");                      \
  }
  SLIDELAB_GL_FUNCTIONS(SLIDELAB_GL_LOAD)
#undef SLIDELAB_GL_LOAD
  return gl;
}

void CheckGlError(const GlApi& gl, const char* what) {
  const GLenum error = gl.GetError();
  if (error != GL_NO_ERROR) {
    char code[16];
    std::snprintf(code, sizeof code, "0x%04x", error);
    throw std::runtime_error(std::string("GL error ") + code + " after " + what);
  }
}

}  // namespace slidelab::render
