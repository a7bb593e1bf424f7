#pragma once
// Readers for recorded table motions: one column of values with a given dt, PEER NGA .AT2, and CSV
// with named columns time and acceleration. Values come back in the file's units; errors name the
// file and line (InputError).

#include <string>
#include <string_view>
#include <vector>

#include "core/scenario.h"

namespace slidelab {

struct RecordSamples {
  std::vector<double> values;  // in the file's units, one per sample, from t = 0
  double dt = 0.0;             // s
};

// `given_dt` is the scenario's dt (0 = not given). A column record needs it; an AT2's header dt wins
// and a different given dt is an error; a CSV's time column gives dt and must be uniform.
RecordSamples ReadRecord(const std::string& path, RecordFormat format, double given_dt);

// The parsers on text already in memory (`path` only names it in messages).
RecordSamples ParseColumnRecord(std::string_view text, const std::string& path, double given_dt);
RecordSamples ParseAt2Record(std::string_view text, const std::string& path, double given_dt);
RecordSamples ParseCsvRecord(std::string_view text, const std::string& path, double given_dt);

// Reads a whole file; throws InputError naming it when it is missing or unreadable.
std::string ReadTextFile(const std::string& path, const std::string& what);

}  // namespace slidelab
