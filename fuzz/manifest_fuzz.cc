// The batch manifest on text (ParseManifest, then the --series name check), as `batch` reads it.
// Bad rows come back as BadRows; a bad header or a series collision is an InputError. Anything
// else is a finding.

#include <cstddef>
#include <cstdint>
#include <string>

#include "cli/batch/batch_manifest.h"
#include "core/base/error.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace slidelab;
  const std::string text(fuzz::AsText(data, size));
  const std::string path = fuzz::ProcessFolder() + "/manifest.csv";
  try {
    const cli::Manifest manifest = cli::ParseManifest(text, path);
    cli::CheckSeriesNames(manifest, path);
  } catch (const InputError&) {
  }
  return 0;
}
