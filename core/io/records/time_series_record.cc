// Two-column records: time (s) and acceleration a line, as many loggers and spreadsheets export them.
#include <utility>

#include "core/io/records/record_numbers.h"
#include "core/io/records/record_reader.h"

namespace slidelab {

namespace {

// The rest of a line after its first number: blanks, or one comma with blanks around it.
const char* SkipSeparator(const char* first, const char* last) {
  while (first < last && (*first == ' ' || *first == '\t')) ++first;
  if (first < last && *first == ',') ++first;
  return first;
}

}  // namespace

RecordSamples ParseTimeSeriesRecord(std::string_view text, const std::string& path, double given_dt) {
  RecordSamples record;
  std::vector<double> times;
  std::vector<std::size_t> lines;
  ForEachRecordLine(text, [&](const char* first, const char* last, std::size_t line) {
    if (*first == '#') return;
    auto refuse = [&] {
      FailRecordAt(path, line, "a time-series record holds two numbers per line, time (s) and acceleration, read whole (got " +
                                   QuotedRecordLine(first, last) + ")");
    };
    double time = 0.0, acceleration = 0.0;
    const char* after_time = ScanOneNumber(first, last, line, path, &time);
    const char* second = SkipSeparator(after_time, last);
    if (second == after_time || second == last) refuse();
    if (ScanOneNumber(second, last, line, path, &acceleration) != last) refuse();
    times.push_back(time);
    lines.push_back(line);
    record.values.push_back(acceleration);
  });
  if (record.values.empty()) FailRecordAt(path, 0, "the record holds no acceleration values");
  record.dt = UniformTimeStep(times, lines, given_dt, path, "time column");
  record.lines = std::move(lines);
  return record;
}

}  // namespace slidelab
