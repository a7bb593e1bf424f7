#include "engines/api/engine_registry.h"

#include <sstream>

#include "core/base/error.h"
#include "engines/api/plot_style.h"

namespace slidelab {

void EngineRegistry::Add(EngineEntry entry) {
  auto slot = std::make_unique<Slot>();
  const PlotStyle style = PlotStyleForIndex(static_cast<int>(slots_.size()));
  if (entry.plot_colour.empty()) entry.plot_colour = style.colour;
  if (entry.plot_dash.empty()) entry.plot_dash = style.dash;
  slot->entry = std::move(entry);
  slots_.push_back(std::move(slot));
}

std::vector<std::string> EngineRegistry::names() const {
  std::vector<std::string> out;
  for (const auto& slot : slots_) out.push_back(slot->entry.name);
  return out;
}

std::vector<std::string> EngineRegistry::compiled_names() const {
  std::vector<std::string> out;
  for (const auto& slot : slots_) {
    if (slot->entry.make) out.push_back(slot->entry.name);
  }
  return out;
}

bool EngineRegistry::known(const std::string& name) const {
  for (const auto& slot : slots_) {
    if (slot->entry.name == name) return true;
  }
  return false;
}

bool EngineRegistry::compiled(const std::string& name) const {
  for (const auto& slot : slots_) {
    if (slot->entry.name == name) return static_cast<bool>(slot->entry.make);
  }
  return false;
}

namespace {
std::string Join(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& name : names) out += (out.empty() ? "" : ", ") + name;
  return out;
}
}  // namespace

const Engine& EngineRegistry::Get(const std::string& name) const {
  for (const auto& slot : slots_) {
    if (slot->entry.name != name) continue;
    if (!slot->entry.make) {
      throw UnsupportedError("the " + name + " engine was not compiled in (" + slot->entry.not_compiled_reason +
                             "); use one of: " + Join(compiled_names()));
    }
    std::lock_guard<std::mutex> lock(slot->making);
    if (!slot->engine) slot->engine = slot->entry.make();  // a throw leaves it unmade: the next call retries
    if (!slot->engine) throw UnsupportedError("the " + name + " engine's entry made no engine");
    return *slot->engine;
  }
  throw InputError("--engines: unknown engine '" + name + "'; known engines: " + Join(names()));
}

const EngineEntry& EngineRegistry::Entry(const std::string& name) const {
  for (const auto& slot : slots_) {
    if (slot->entry.name == name) return slot->entry;
  }
  throw InputError("unknown engine '" + name + "'; known engines: " + Join(names()));
}

std::vector<std::string> ParseEngineList(const EngineRegistry& registry, const std::string& list) {
  std::vector<std::string> names;
  std::stringstream in(list);
  std::string name;
  while (std::getline(in, name, ',')) {
    if (name.empty()) continue;
    if (!registry.known(name)) {
      throw InputError("--engines: unknown engine '" + name + "'; known engines: " + Join(registry.names()));
    }
    names.push_back(name);
  }
  if (names.empty()) throw InputError("--engines: give at least one engine (e.g. coupled,decoupled,newmark)");
  return names;
}

}  // namespace slidelab
