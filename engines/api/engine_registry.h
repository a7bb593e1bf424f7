#pragma once
// The engines this build knows, compiled in or not, with what the rest of the program needs to know of
// each (its scenario section, its kind, compare's default tolerances, its plot style). Adding an engine
// is one folder and one line in builtin_engines.cc (docs/adding-an-engine.md).

#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "core/compare/compare_verdicts.h"
#include "core/model/scenario_sections.h"
#include "engines/api/engine.h"

namespace slidelab {

// A native formulation (the reference physics) or a physics engine (a time-stepped contact model).
enum class EngineKind { kNative, kPhysics };

struct EngineEntry {
  std::string name;
  std::string description;
  EngineKind kind = EngineKind::kNative;
  // Empty when not compiled in. Called the first time the engine is asked for (Get), not at
  // registration: a physics engine's make opens its module (engines/api/engine_module.h).
  std::function<std::unique_ptr<Engine>()> make;
  std::string not_compiled_reason;                // why `make` is empty
  // Scenario keys the engine reads (engines.<name>); a stub has them too, so a file loads in every build.
  std::vector<SectionSpec> sections;
  // compare's tolerances for the engine where the scenario gives none (docs/compare.md); empty: its
  // metrics are reported, not judged.
  std::vector<Tolerance> agreement_tolerances;
  // gnuplot colour and dash pattern of its curves in compare's plots. Left empty, the registry
  // fills them in from the engine's index (engines/api/plot_style.h), so each engine has its own.
  std::string plot_colour;
  std::string plot_dash;
};

class EngineRegistry {
 public:
  // The built-in engines, registered with their scenario sections on first use.
  static EngineRegistry& Global();

  void Add(EngineEntry entry);
  std::vector<std::string> names() const;           // every known engine, in the order added
  std::vector<std::string> compiled_names() const;  // those that can run
  bool known(const std::string& name) const;
  bool compiled(const std::string& name) const;
  // Throws InputError for an unknown name and UnsupportedError ("the bullet engine was not compiled
  // in; use one of: ...") for one that is known but not compiled, or whose module cannot be loaded.
  // The engine is made on the first call (safe from several threads at once) and kept.
  const Engine& Get(const std::string& name) const;
  // The entry of a known engine, compiled in or not; throws InputError for an unknown name.
  const EngineEntry& Entry(const std::string& name) const;

 private:
  struct Slot {
    EngineEntry entry;
    mutable std::mutex making;  // guards engine: made on first use
    mutable std::unique_ptr<Engine> engine;
  };
  std::vector<std::unique_ptr<Slot>> slots_;
};

// Parses "a,b,c" into engine names, each checked to be known to `registry` (InputError otherwise).
std::vector<std::string> ParseEngineList(const EngineRegistry& registry, const std::string& list);

}  // namespace slidelab
