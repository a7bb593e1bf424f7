// A lab recording (CSV) and its sidecar (YAML), on text: the input's part before the separator
// line (fuzz_input.h) is the CSV, the part after it, when there is one, the sidecar. An InputError
// is a documented refusal; anything else is a finding.

#include <cstddef>
#include <cstdint>

#include "core/base/error.h"
#include "core/lab/lab_recording.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace slidelab;
  const auto [csv, sidecar] = fuzz::SplitParts(fuzz::AsText(data, size));
  try {
    ParseLabRecording(csv, "fuzz_lab.csv", sidecar.value_or(""), sidecar ? "fuzz_lab.yaml" : "");
  } catch (const InputError&) {
  }
  return 0;
}
