// GlContext on OSMesa (Debian libosmesa6-dev: Mesa's gallium llvmpipe rasterizer on the CPU).
// Upstream Mesa removed OSMesa in 25.1; EGL surfaceless is the successor behind the same interface.
// libOSMesa is opened with dlopen when the first context is made, not linked: it needs libLLVM,
// whose loading and relocation cost every slidelab process ~0.1 s at start-up, verbs that draw
// nothing included. Only the header's types and constants are used at compile time.
#include <GL/osmesa.h>
#include <dlfcn.h>

#include <cstdlib>
#include <string>
#include <type_traits>
#include <vector>

#include "render/gl_context.h"
#include "render/render_error.h"

namespace slidelab::render {

namespace {

// The OSMesa entry points this file calls, from the library opened once for the whole process (it
// is never closed: Mesa keeps threads and atexit handlers that must outlive every context).
struct OsMesaLibrary {
  decltype(&OSMesaCreateContextAttribs) create_context_attribs = nullptr;
  decltype(&OSMesaMakeCurrent) make_current = nullptr;
  decltype(&OSMesaDestroyContext) destroy_context = nullptr;
  decltype(&OSMesaGetProcAddress) get_proc_address = nullptr;
};

#ifndef SLIDELAB_OSMESA_SONAME
#define SLIDELAB_OSMESA_SONAME "libOSMesa.so.8"
#endif

// Throws RenderEnvironmentError (exit 2) naming the library and what to install when it cannot be
// opened or lacks an entry point.
const OsMesaLibrary& LoadOsMesa() {
  static const OsMesaLibrary library = [] {
    void* handle = ::dlopen(SLIDELAB_OSMESA_SONAME, RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      const char* why = ::dlerror();
      throw RenderEnvironmentError(std::string("cannot load OSMesa, which draws the frames (") + (why ? why : "") +
                                   "); install it: apt-get install libosmesa6");
    }
    OsMesaLibrary loaded;
    const auto symbol = [&](auto* slot, const char* name) {
      *slot = reinterpret_cast<std::remove_pointer_t<decltype(slot)>>(::dlsym(handle, name));
      if (!*slot) throw RenderEnvironmentError(std::string(SLIDELAB_OSMESA_SONAME " has no ") + name);
    };
    symbol(&loaded.create_context_attribs, "OSMesaCreateContextAttribs");
    symbol(&loaded.make_current, "OSMesaMakeCurrent");
    symbol(&loaded.destroy_context, "OSMesaDestroyContext");
    symbol(&loaded.get_proc_address, "OSMesaGetProcAddress");
    return loaded;
  }();
  return library;
}

class OsMesaContext final : public GlContext {
 public:
  OsMesaContext(OSMesaContext context, std::string description)
      : context_(context), description_(std::move(description)) {}
  ~OsMesaContext() override { LoadOsMesa().destroy_context(context_); }
  OsMesaContext(const OsMesaContext&) = delete;
  OsMesaContext& operator=(const OsMesaContext&) = delete;

  void* ProcAddress(const char* name) const override {
    return reinterpret_cast<void*>(LoadOsMesa().get_proc_address(name));
  }
  std::string description() const override { return description_; }
  void set_description(std::string description) { description_ = std::move(description); }
  bool MakeCurrent() {
    return LoadOsMesa().make_current(context_, window_buffer_.data(), GL_UNSIGNED_BYTE, kWindowSize, kWindowSize);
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
  const OsMesaLibrary& osmesa = LoadOsMesa();
  OSMesaContext context = osmesa.create_context_attribs(attributes, nullptr);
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
  auto get_string = reinterpret_cast<GetString>(osmesa.get_proc_address("glGetString"));
  const auto text = [&](unsigned int name) {
    const unsigned char* value = get_string ? get_string(name) : nullptr;
    return value ? std::string(reinterpret_cast<const char*>(value)) : std::string("?");
  };
  holder->set_description("OSMesa " + text(GL_VERSION) + ", " + text(GL_RENDERER));
  return holder;
}

}  // namespace slidelab::render
