#include "core/io/result_writer.h"

#include <fmt/format.h>

#include <cstdio>
#include <filesystem>

#include "core/base/atomic_file.h"
#include "core/base/content_hash.h"
#include "core/io/scenario_hash.h"
#include "core/io/scenario_json.h"
#include "core/base/version.h"

namespace slidelab {

const char* SlidelabVersion() { return kSlidelabVersion; }

std::string ResultCsv(const Result& result) {
  fmt::memory_buffer out;
  for (std::size_t c = 0; c < result.channels.size(); ++c) {
    fmt::format_to(std::back_inserter(out), "{}{}", c ? "," : "", result.channels[c].name);
  }
  out.push_back('\n');
  const std::size_t rows = result.rows();
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::size_t c = 0; c < result.columns.size(); ++c) {
      // 10 significant digits: below every tolerance the project states, and round-trips the time base.
      fmt::format_to(std::back_inserter(out), "{}{:.10g}", c ? "," : "", result.columns[c][r]);
    }
    out.push_back('\n');
  }
  return fmt::to_string(out);
}

std::string CsvHash(const std::string& csv_text) { return HashHex(Fnv1a(kFnvOffset, csv_text)); }

nlohmann::ordered_json ResultJson(const Result& result, const Summary& summary, const std::string& csv_name,
                                  const std::string& csv_hash) {
  nlohmann::ordered_json j;
  j["tool"] = "slidelab";
  j["version"] = SlidelabVersion();
  j["engine"] = result.engine;
  j["csv"] = csv_name;
  if (!csv_hash.empty()) j["csv_hash"] = csv_hash;
  j["scenario"] = ScenarioToJson(*result.scenario);
  j["scenario_hash"] = ScenarioHash(*result.scenario);
  nlohmann::ordered_json units = nlohmann::ordered_json::object();
  for (const auto& channel : result.channels) units[channel.name] = channel.unit;
  j["units"] = units;
  j["settings"] = result.engine_info;
  nlohmann::ordered_json events = nlohmann::ordered_json::array();
  for (const auto& event : result.events) {
    events.push_back({{"time", event.time}, {"kind", EventKindName(event.kind)}, {"direction", event.direction}});
  }
  j["events"] = events;
  const nlohmann::ordered_json summary_json = SummaryToJson(summary);
  for (const auto& [key, value] : summary_json.items()) j[key] = value;
  j["wall_time_s"] = result.wall_time_s;
  return j;
}

std::string ResultJsonPath(const std::string& out_dir, const std::string& scenario_name, const std::string& engine) {
  return (std::filesystem::path(out_dir) / (scenario_name + "." + engine + ".json")).string();
}

WrittenFiles WriteResult(const Result& result, const Summary& summary, const std::string& out_dir) {
  const std::string stem = result.scenario->name + "." + result.engine;
  WrittenFiles files;
  files.csv = (std::filesystem::path(out_dir) / (stem + ".csv")).string();
  files.json = ResultJsonPath(out_dir, result.scenario->name, result.engine);
  const std::string csv = ResultCsv(result);
  const std::string json = ResultJson(result, summary, stem + ".csv", CsvHash(csv)).dump(2) + "\n";
  // Both written and flushed before either is renamed: a full disk or a failing write replaces
  // neither. Then the CSV, then the JSON: a stop between the renames leaves a new CSV beside the old
  // JSON, whose csv_hash ReadResult finds does not match, so the pair is refused, never read as one.
  AtomicFile csv_file(files.csv), json_file(files.json);
  csv_file.Write(csv);
  json_file.Write(json);
  csv_file.Prepare();
  json_file.Prepare();
  csv_file.Commit();
  try {
    json_file.Commit();
  } catch (const std::exception&) {
    // The new CSV must not stay beside the old JSON: neither is left, and the run says why.
    std::remove(files.csv.c_str());
    std::remove(files.json.c_str());
    throw;
  }
  return files;
}

}  // namespace slidelab
