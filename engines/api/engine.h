#pragma once
// The narrow interface every formulation and physics engine implements: say whether it can run a
// scenario (and why not), then run it to a Result. Native formulations and physics engines register
// alike, so comparing formulations and comparing engines are one mechanism.

#include <memory>
#include <optional>
#include <string>

#include "core/base/run_progress.h"
#include "core/model/result.h"
#include "core/model/scenario.h"

namespace slidelab {

// A setting (engines.<name>.<key>) that cannot work with a scenario, found before any engine runs:
// the command names the file's line for `key` (a full dotted path), the rule and the value.
struct SettingProblem {
  std::string key;
  std::string rule;
  std::string value;
};

class Engine {
 public:
  virtual ~Engine() = default;
  virtual std::string name() const = 0;
  virtual std::string description() const = 0;
  // nullopt when the engine can run the scenario as given; otherwise the reason it cannot
  // (an unsupported feature is refused, never dropped silently).
  virtual std::optional<std::string> CannotRun(const Scenario& scenario) const = 0;
  // nullopt when the engine's settings suit the scenario (none to check by default). The commands
  // ask every requested engine before the first runs, so bad input stops them before any output is
  // written; only asked of an engine whose CannotRun is nullopt.
  virtual std::optional<SettingProblem> CheckSettings(const Scenario& /*scenario*/) const { return std::nullopt; }

  // Throws UnsupportedError with CannotRun's reason; RunError for a non-finite or runaway state
  // (the message names the time and the channel). Sets the result's wall time and attaches the
  // scenario: this overload shares `scenario` itself with the Result (run several engines on one
  // scenario without copying it), the other shares one copy of it. `progress`, when given, hears
  // the simulated time reached of the scenario's end time as the run goes (RunProgress).
  Result Run(std::shared_ptr<const Scenario> scenario, const RunProgress::Callback& progress = {}) const;
  Result Run(const Scenario& scenario, const RunProgress::Callback& progress = {}) const {
    return Run(std::make_shared<const Scenario>(scenario), progress);
  }

 protected:
  // `progress`: At(simulated time) as the run goes (a default one reports nothing).
  virtual Result DoRun(const Scenario& scenario, RunProgress& progress) const = 0;
};

}  // namespace slidelab
