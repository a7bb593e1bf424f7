#pragma once
// Writes a Result as DIR/<scenario>.<engine>.csv and .json (docs/outputs.md), each to a temporary
// name renamed into place; the JSON's csv_hash ties it to its CSV, so a torn pair is refused.

#include <string>

#include "core/model/result.h"
#include "core/model/summary.h"

namespace slidelab {

std::string ResultCsv(const Result& result);
// 16 hex digits, FNV-1a of the CSV's bytes: the JSON's `csv_hash`.
std::string CsvHash(const std::string& csv_text);
// `csv_hash` empty: no csv_hash key.
nlohmann::ordered_json ResultJson(const Result& result, const Summary& summary, const std::string& csv_name,
                                  const std::string& csv_hash = "");

struct WrittenFiles {
  std::string csv;
  std::string json;
};
// DIR/<scenario>.<engine>.json, the run JSON WriteResult writes.
std::string ResultJsonPath(const std::string& out_dir, const std::string& scenario_name, const std::string& engine);

// Returns the paths written. Throws OutputError (core/base/error.h) naming the file and the OS reason when a
// write, flush or rename fails; then neither file was replaced, or (a failed second rename) neither
// is left.
WrittenFiles WriteResult(const Result& result, const Summary& summary, const std::string& out_dir);

// The version string of this build.
const char* SlidelabVersion();

}  // namespace slidelab
