// One record format (SLIDELAB_FUZZ_RECORD_FORMAT, as a scenario's excitation.format names it) read
// as a user's scenario reads it: the input is written to a file of the process's own folder and a
// fixed scenario names it, so that the path reader, the parser, the conversion to m/s2 and the
// work limits all run. A column record is given dt 0.01 s (it states none); the other formats state
// or imply their own. An InputError is a documented refusal; anything else is a finding.

#include <cstddef>
#include <cstdint>
#include <string>

#include "core/base/error.h"
#include "core/io/scenario_loader.h"
#include "engines/builtin_engines.h"
#include "fuzz_input.h"

namespace {

const std::string kFormat = SLIDELAB_FUZZ_RECORD_FORMAT;

std::string ScenarioText(const std::string& record_path) {
  return "name: fuzz_record\n"
         "body: {kind: rigid, base: {mass: 50.0, size: [0.6, 0.5, 0.1]}}\n"
         "interface: {condition: free, friction: {law: coulomb, static: 0.2, kinetic: 0.2}}\n"
         "excitation: {kind: record, file: '" + record_path + "', format: " + kFormat +
         (kFormat == "column" ? ", dt: 0.01" : "") + ", tail: 1.0}\n"
         "simulation: {output_dt: 0.01}\n";
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace slidelab;
  const std::string path = fuzz::WriteInput("record." + kFormat, fuzz::AsText(data, size));
  try {
    LoadScenarioFromText(ScenarioText(path), "fuzz_record.yaml", fuzz::ProcessFolder(), BuiltinScenarioSections());
  } catch (const InputError&) {
  }
  return 0;
}
