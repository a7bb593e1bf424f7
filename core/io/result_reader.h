#pragma once
// Reads a saved result back: DIR/<name>.<engine>.json (written by result_writer.h) and the CSV it
// names beside it, into a Result. The scenario comes from the JSON's "scenario" (JSON is YAML, so it
// loads with LoadScenarioFromText and is validated as a scenario file is).

#include <string>

#include "core/model/result.h"
#include "core/model/scenario_sections.h"
#include "core/model/summary.h"

namespace slidelab {

// Throws InputError naming the file, line and column (and the key or channel) for a file that cannot
// be read, is not valid JSON/CSV, or does not hold a slidelab result: a missing key, an unknown event
// kind, a row with the wrong number of fields, a field that is not a finite number, a time base that
// does not increase, a CSV whose bytes do not match the JSON's csv_hash (a pair torn by a stop
// between its two renames; a JSON without csv_hash, from before it was written, is read unchecked).
Result ReadResult(const std::string& json_path, const ScenarioSections& sections);

// The summary keys of a result JSON (SummaryToJson), each read under its name or, in a JSON written
// before a rename, its old name (RenamedSummaryKeys), so old results keep reading. Throws InputError
// naming the file and the key for one missing under both names or not of its type.
Summary ReadSummary(const std::string& json_path);

}  // namespace slidelab
