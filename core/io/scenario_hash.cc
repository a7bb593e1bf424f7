#include "core/io/scenario_hash.h"

#include <fmt/format.h>

#include <cstdint>
#include <cstring>
#include <string_view>

#include "core/base/content_hash.h"
#include "core/io/scenario_json.h"

namespace slidelab {

namespace {

void Mix(std::uint64_t* hash, std::string_view bytes) { *hash = Fnv1a(*hash, bytes); }

void MixNumber(std::uint64_t* hash, double value) {
  char bytes[sizeof value];
  std::memcpy(bytes, &value, sizeof value);
  Mix(hash, std::string_view(bytes, sizeof bytes));
}

}  // namespace

std::string ScenarioHash(const Scenario& scenario) {
  nlohmann::ordered_json json = ScenarioToJson(scenario);
  json.erase("name");
  json.erase("description");
  if (json["excitation"].contains("file") && scenario.excitation.record() != nullptr &&
      !scenario.excitation.record()->path.empty()) json["excitation"].erase("file");
  std::uint64_t hash = kFnvOffset;
  Mix(&hash, json.dump());
  if (const RecordExcitation* record = scenario.excitation.record()) {
    MixNumber(&hash, record->sample_dt);
    for (const double value : record->acceleration) MixNumber(&hash, value);
  }
  return fmt::format("{:016x}", hash);
}

}  // namespace slidelab
