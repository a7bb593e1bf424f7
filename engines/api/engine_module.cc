#include "engines/api/engine_module.h"

#include <dlfcn.h>

#include <filesystem>
#include <map>
#include <mutex>

#include "core/base/error.h"

namespace slidelab {
namespace {

std::mutex& LinkedMutex() {
  static std::mutex mutex;
  return mutex;
}

std::map<std::string, EngineMaker>& Linked() {
  static std::map<std::string, EngineMaker> linked;
  return linked;
}

// dlerror()'s message, without the file's name it starts with when the message names it already.
std::string LastDlError(const std::string& path) {
  const char* error = dlerror();
  std::string message = error ? error : "unknown error";
  if (message.rfind(path + ": ", 0) == 0) message.erase(0, path.size() + 2);
  return message;
}

}  // namespace

void LinkEngine(const std::string& name, EngineMaker make) {
  std::lock_guard<std::mutex> lock(LinkedMutex());
  Linked()[name] = make;
}

std::string EngineModulePath(const std::string& name) {
  std::error_code error;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
  const std::filesystem::path folder = error ? std::filesystem::path(".") : self.parent_path();
  return (folder / ("slidelab_engine_" + name + ".so")).string();
}

std::unique_ptr<Engine> MakeEngineFromModule(const std::string& name) {
  {
    std::lock_guard<std::mutex> lock(LinkedMutex());
    const auto linked = Linked().find(name);
    if (linked != Linked().end()) return linked->second();
  }
  const std::string path = EngineModulePath(name);
  // RTLD_LOCAL: one engine's libraries never resolve another's symbols (DART beside Bullet); the
  // module's references to slidelab itself resolve to the executable's exported copy (one of each
  // global: memory reuse, registries, exception types).
  void* module = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!module) {
    throw UnsupportedError("cannot load the " + name + " engine's module " + path + ": " + LastDlError(path));
  }
  const std::string symbol = "slidelab_make_engine_" + name;
  dlerror();
  void* entry = dlsym(module, symbol.c_str());
  if (!entry) {
    throw UnsupportedError("the " + name + " engine's module " + path + " has no " + symbol + ": " + LastDlError(path));
  }
  auto make = reinterpret_cast<Engine* (*)()>(entry);
  return std::unique_ptr<Engine>(make());
}

}  // namespace slidelab
