#pragma once
// Readers for recorded table motions: one column of values with a given dt, two columns of time and
// acceleration, PEER NGA .AT2, CSV with named columns time and acceleration, K-NET/KiK-net ASCII and
// COSMOS V2. Values come back in the file's units (`units` says which when the file states them);
// errors name the file and line (InputError).

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/model/scenario.h"

namespace slidelab {

// Values one a line on consecutive lines: values[first_value + k] is on file line `line` + k.
struct RecordLineRun {
  std::size_t first_value = 0;
  std::size_t line = 0;
};

struct RecordSamples {
  std::vector<double> values;  // in the file's units, one per sample, from t = 0
  double dt = 0.0;             // s
  std::optional<RecordUnits> units;  // set when the file states its units (K-NET, COSMOS)
  // Where each value is in the file, for a rule checked after reading: `lines`, the line of each
  // value, or (one value a line, the column format) `line_runs`, one entry per run of lines without
  // a blank between them. Read it with LineOf.
  std::vector<std::size_t> lines;
  std::vector<RecordLineRun> line_runs;
  // The file line of values[i]; 0 when not known.
  std::size_t LineOf(std::size_t i) const;
};

// `given_dt` is the scenario's dt (0 = not given). A column record needs it; an AT2's header dt wins
// and a different given dt is an error; a CSV's time column gives dt and must be uniform.
RecordSamples ReadRecord(const std::string& path, RecordFormat format, double given_dt);

// The parsers on text already in memory (`path` only names it in messages).
RecordSamples ParseColumnRecord(std::string_view text, const std::string& path, double given_dt);
RecordSamples ParseAt2Record(std::string_view text, const std::string& path, double given_dt);
RecordSamples ParseCsvRecord(std::string_view text, const std::string& path, double given_dt);
// Two numbers a line, time (s) and acceleration, separated by blanks or one comma; '#' lines are
// comments. The time column must be uniform within 1 % of a step; dt is taken from it (the first row
// is the motion's t = 0) and a given dt that differs by more than 1 % of a step is an error.
RecordSamples ParseTimeSeriesRecord(std::string_view text, const std::string& path, double given_dt);
// K-NET / KiK-net ASCII: 17 header lines ("Sampling Freq(Hz) 100Hz", "Scale Factor 3920(gal)/6182761"),
// then integer counts; values = counts x scale factor, in gal, minus their mean (NIED's counts carry
// an offset that users remove this way). A given dt must equal 1 / sampling frequency.
RecordSamples ParseKnetRecord(std::string_view text, const std::string& path, double given_dt);
// COSMOS V2 (volume 2, processed): the first data block of the file (acceleration), its point count
// and units from the line "N acceleration pts, approx T secs, units=cm/sec2(04), Format=(8F10.5)",
// the time step from real-header entry 34 (sampling interval, s). A given dt must equal it.
RecordSamples ParseCosmosRecord(std::string_view text, const std::string& path, double given_dt);

// The lower-case name of a format as the scenario writes it (column, time-series, at2, csv, knet, cosmos).
const char* RecordFormatName(RecordFormat format);

// m/s^2 per unit: g 9.80665, gal 0.01, m/s2 1.
double RecordUnitsToSi(RecordUnits units);

}  // namespace slidelab
