#pragma once
// A current OpenGL context with no window, display or GPU. The renderer sees only this interface,
// so the OSMesa implementation (osmesa_context.cc) can be replaced by an EGL surfaceless one
// (EGL_MESA_platform_surfaceless) without touching the drawing code: all drawing goes to
// framebuffer objects, never to a default framebuffer.

#include <memory>
#include <string>

namespace slidelab::render {

class GlContext {
 public:
  virtual ~GlContext() = default;
  // The address of a GL entry point (core or extension), or nullptr when this context has none.
  virtual void* ProcAddress(const char* name) const = 0;
  // What was created, e.g. "OSMesa 4.5 (Core Profile) Mesa 22.3.6, llvmpipe (LLVM 15.0.6, 256 bits)".
  virtual std::string description() const = 0;
};

struct GlContextRequest {
  int major_version = 3;  // core profile, this version or later
  int minor_version = 3;
};

// Creates the context and makes it current on the calling thread. Throws RenderEnvironmentError
// (exit 2) when it cannot be created, saying why and what to install.
std::unique_ptr<GlContext> CreateOffscreenContext(const GlContextRequest& request = {});

}  // namespace slidelab::render
