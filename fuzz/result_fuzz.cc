// A saved result as `render` and `compare` read it back: the input's part before the separator line
// (fuzz_input.h) is written as result.json, the part after it, when there is one, as result.csv
// (the seeds' JSON names "csv": "result.csv"), in the process's own folder; then ReadSummary and
// ReadResult read them. An InputError is a documented refusal; anything else is a finding.

#include <cstddef>
#include <cstdint>
#include <string>

#include "core/base/error.h"
#include "core/io/result_reader.h"
#include "engines/builtin_engines.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace slidelab;
  const auto [json, csv] = fuzz::SplitParts(fuzz::AsText(data, size));
  const std::string json_path = fuzz::WriteInput("result.json", json);
  if (csv) {
    fuzz::WriteInput("result.csv", *csv);
  } else {
    fuzz::RemoveInput("result.csv");
  }
  try {
    ReadSummary(json_path);
  } catch (const InputError&) {
  }
  try {
    ReadResult(json_path, BuiltinScenarioSections());
  } catch (const InputError&) {
  }
  return 0;
}
