// The scenario loader on YAML text (LoadScenarioFromText, with the CLI's sections). A scenario's
// relative record path resolves in the process's own empty folder. An InputError is the loader
// refusing bad input as documented; any other exception, a crash, a leak or undefined behaviour is
// a finding.

#include <cstddef>
#include <cstdint>
#include <string>

#include "core/base/error.h"
#include "core/io/scenario_loader.h"
#include "engines/builtin_engines.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace slidelab;
  const std::string text(fuzz::AsText(data, size));
  try {
    LoadScenarioFromText(text, "fuzz.yaml", fuzz::ProcessFolder(), BuiltinScenarioSections());
  } catch (const InputError&) {
  }
  return 0;
}
