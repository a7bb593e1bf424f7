// GlContext on OSMesa (Debian libosmesa6-dev: Mesa's gallium llvmpipe rasterizer on the CPU).
// Upstream Mesa removed OSMesa in 25.1; EGL surfaceless is the successor behind the same interface.
#include <GL/osmesa.h>

#include <cstdlib>
#include <vector>

#include "render/gl_context.h"
#include "render/render_error.h"

namespace slidelab::render {

namespace {

class OsMesaContext final : public GlContext {
 public:
  OsMesaContext(OSMesaContext context, std::string description)
      : context_(context), description_(std::move(description)) {}
  ~OsMesaContext() override { OSMesaDestroyContext(context_); }
  OsMesaContext(const OsMesaContext&) = delete;
  OsMesaContext& operator=(const OsMesaContext&) = delete;

  void* ProcAddress(const char* name) const override {
    return reinterpret_cast<void*>(OSMesaGetProcAddress(name));
  }
  std::string description() const override { return description_; }
  void set_description(std::string description) { description_ = std::move(description); }
  bool MakeCurrent() {
    return OSMesaMakeCurrent(context_, window_buffer_.data(), GL_UNSIGNED_BYTE, kWindowSize, kWindowSize);
  }

 private:
  // OSMesa needs a colour buffer to make a context current; drawing goes to FBOs, so it stays tiny.
  static constexpr int kWindowSize = 4;
  std::vector<unsigned char> window_buffer_ = std::vector<unsigned char>(kWindowSize * kWindowSize * 4);
  OSMesaContext context_;
  std::string description_;
};

}  // namespace

std::unique_ptr<GlContext> CreateOffscreenContext(const GlContextRequest& request) {
  const std::string wanted = "an off-screen OpenGL " + std::to_string(request.major_version) + "." +
                             std::to_string(request.minor_version) + " core-profile context with OSMesa";
  // No depth, stencil or accumulation on the window buffer: the FBOs carry their own.
  const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_STENCIL_BITS, 0,
                            OSMESA_ACCUM_BITS, 0, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION, request.major_version,
                            OSMESA_CONTEXT_MINOR_VERSION, request.minor_version, 0};
  OSMesaContext context = OSMesaCreateContextAttribs(attributes, nullptr);
  if (!context) {
    std::string hint = "Mesa's llvmpipe (Debian libosmesa6) provides 4.5";
    if (const char* override_version = std::getenv("MESA_GL_VERSION_OVERRIDE")) {
      hint = "MESA_GL_VERSION_OVERRIDE=" + std::string(override_version) + " is set in the environment and limits it";
    }
    throw RenderEnvironmentError("cannot create " + wanted + " (OSMesaCreateContextAttribs failed; " + hint + ")");
  }
  using GetString = const unsigned char* (*)(unsigned int);
  auto holder = std::make_unique<OsMesaContext>(context, "");
  if (!holder->MakeCurrent()) {
    throw RenderEnvironmentError("cannot make " + wanted + " current (OSMesaMakeCurrent failed)");
  }
  auto get_string = reinterpret_cast<GetString>(OSMesaGetProcAddress("glGetString"));
  const auto text = [&](unsigned int name) {
    const unsigned char* value = get_string ? get_string(name) : nullptr;
    return value ? std::string(reinterpret_cast<const char*>(value)) : std::string("?");
  };
  holder->set_description("OSMesa " + text(GL_VERSION) + ", " + text(GL_RENDERER));
  return holder;
}

}  // namespace slidelab::render
