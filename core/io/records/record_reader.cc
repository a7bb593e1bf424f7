#include "core/io/records/record_reader.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <sstream>

#include "core/base/error.h"
#include "core/base/text_file.h"
#include "core/base/text_split.h"
#include "core/io/records/record_numbers.h"

namespace slidelab {

namespace {

[[noreturn]] void Fail(const std::string& path, std::size_t line, const std::string& rule) {
  FailRecordAt(path, line, rule);
}

void ParseNumbers(const char* first, const char* last, std::size_t line, const std::string& path,
                  std::vector<double>* out) {
  ScanRecordNumbers(first, last, line, path, out);
}

void RequireSamples(const RecordSamples& record, const std::string& path) {
  if (record.values.empty()) Fail(path, 0, "the record holds no acceleration values");
}

void RequireDt(double dt, const std::string& path, const std::string& rule) {
  if (!(dt > 0.0) || !std::isfinite(dt)) Fail(path, 0, rule);
}

std::string Lower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return std::tolower(c); });
  return text;
}

}  // namespace

double RecordUnitsToSi(RecordUnits units) {
  switch (units) {
    case RecordUnits::kG: return kStandardGravity;
    case RecordUnits::kGal: return 0.01;
    case RecordUnits::kMetersPerSecondSquared: return 1.0;
  }
  return 1.0;
}

const char* RecordFormatName(RecordFormat format) {
  switch (format) {
    case RecordFormat::kColumn: return "column";
    case RecordFormat::kAt2: return "at2";
    case RecordFormat::kCsv: return "csv";
    case RecordFormat::kKnet: return "knet";
    case RecordFormat::kCosmos: return "cosmos";
    case RecordFormat::kTimeSeries: return "time-series";
  }
  return "unknown";
}

std::size_t RecordSamples::LineOf(std::size_t i) const {
  if (i < lines.size()) return lines[i];
  if (i >= values.size() || line_runs.empty()) return 0;
  // The last run starting at or before value i.
  const auto after = std::upper_bound(line_runs.begin(), line_runs.end(), i,
                                      [](std::size_t value, const RecordLineRun& run) { return value < run.first_value; });
  if (after == line_runs.begin()) return 0;
  const RecordLineRun& run = *(after - 1);
  return run.line + (i - run.first_value);
}

namespace {

bool IsLineBlank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

// The column format in one pass over the text: blanks, one number (a leading '+' allowed), blanks,
// the line's end. Returns false at the first line it does not take as it is (not a number, not
// finite, more than one number); the checked reader below then names that line and its rule, so
// the two accept exactly the same files and give the same values (the same RecordFromChars on
// the same characters).
bool ScanColumnValues(std::string_view text, RecordSamples* record) {
  const char* position = text.data();
  const char* const end = position + text.size();
  std::size_t line = 1;
  bool in_run = false;  // the previous line held a value
  while (position < end) {
    while (position < end && IsLineBlank(*position)) ++position;
    if (position == end) break;
    if (*position == '\n') {
      ++position;
      ++line;
      in_run = false;
      continue;
    }
    if (*position == '+') ++position;
    double value = 0.0;
    const auto [after, error] = RecordFromChars(position, end, &value);
    if (error != std::errc() || after == position || !std::isfinite(value)) return false;
    position = after;
    while (position < end && IsLineBlank(*position)) ++position;
    if (position < end && *position != '\n') return false;
    if (!in_run) record->line_runs.push_back({record->values.size(), line});
    in_run = true;
    record->values.push_back(value);
    if (position < end) {
      ++position;
      ++line;
    }
  }
  return true;
}

// What to reserve for a column record: its size over the mean length of its first 64 lines, 1 %
// over (a printed record's lines are of one length or nearly). The old size / 10 reserved 40 %
// more than a %E record needs, enough to take a record of 3 to 4 M values past glibc's largest
// mmap threshold (32 MiB), where every read maps fresh pages and faults them in one at a time;
// counting every line first cost a third of the parse of many small files. A record whose later
// lines are shorter grows the vector as usual.
std::size_t ColumnValuesEstimate(std::string_view text) {
  std::size_t lines = 0, position = 0;
  while (lines < 64 && position < text.size()) {
    const std::size_t newline = text.find('\n', position);
    if (newline == std::string_view::npos) break;
    position = newline + 1;
    ++lines;
  }
  if (lines < 64) return text.size() / 2 + 1;  // a short record: at most this many values
  return text.size() * lines / position * 101 / 100 + lines;
}

// The column format line by line, each line checked whole: what names a bad line.
RecordSamples ParseColumnChecked(std::string_view text, const std::string& path, double given_dt) {
  RecordSamples record;
  record.dt = given_dt;
  // One number per line, read whole: "0.01 0.02", "1.0.0" or "1-2" would otherwise read as two
  // samples and shift the rest of the record.
  ForEachRecordLine(text, [&](const char* first, const char* last, std::size_t line) {
    double value = 0.0;
    if (ScanOneNumber(first, last, line, path, &value) != last) {
      Fail(path, line, "a column record holds one number per line, read whole (got " + QuotedRecordLine(first, last) +
                           "); time and acceleration in two columns are format: time-series");
    }
    record.values.push_back(value);
    record.lines.push_back(line);
  });
  return record;
}

}  // namespace

RecordSamples ParseColumnRecord(std::string_view text, const std::string& path, double given_dt) {
  RequireDt(given_dt, path, "a column record needs excitation.dt > 0 (the file has no time step)");
  RecordSamples record;
  record.dt = given_dt;
  record.values.reserve(ColumnValuesEstimate(text));
  if (!ScanColumnValues(text, &record)) record = ParseColumnChecked(text, path, given_dt);
  RequireSamples(record, path);
  return record;
}

RecordSamples ParseAt2Record(std::string_view text, const std::string& path, double given_dt) {
  // Four header lines; the fourth holds NPTS and DT, as "NPTS=  1234, DT= .0050 SEC" (NGA West2)
  // or as two leading numbers "1234  .0050" (the older PEER format).
  std::size_t pos = 0;
  std::string_view header4;
  for (int line = 0; line < 4; ++line) {
    const std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) Fail(path, line + 1, "an AT2 file needs four header lines");
    if (line == 3) header4 = text.substr(pos, end - pos);
    pos = end + 1;
  }
  const std::string header = Lower(std::string(header4));
  double npts = -1.0;
  double dt = 0.0;
  auto number_after = [&](const std::string& key, double* value) {
    std::size_t at = header.find(key);
    if (at == std::string::npos) return false;
    at = header.find_first_of("=", at);
    if (at == std::string::npos) return false;
    ++at;
    while (at < header.size() && header[at] == ' ') ++at;
    auto [end, error] = std::from_chars(header.data() + at, header.data() + header.size(), *value);
    (void)end;
    return error == std::errc();
  };
  double npts_value = 0.0;
  if (number_after("npts", &npts_value) && number_after("dt", &dt)) {
    npts = npts_value;
  } else {
    std::vector<double> leading;
    try {
      const std::size_t unit = header.find_first_not_of("0123456789.eE+- \t\r,");
      ParseNumbers(header.data(), header.data() + (unit == std::string::npos ? header.size() : unit), 4, path, &leading);
    } catch (const InputError&) {
      leading.clear();
    }
    if (leading.size() < 2) Fail(path, 4, "AT2 header line 4 must give NPTS and DT (got '" + std::string(header4) + "')");
    npts = leading[0];
    dt = leading[1];
  }
  // Each value takes at least a digit and a separator: a count past the bytes left is a bad header,
  // refused before anything is reserved for it.
  const double bytes_left = static_cast<double>(text.size() - pos);
  if (!(npts >= 0.0) || npts != std::floor(npts) || npts > bytes_left) {
    std::ostringstream message;
    message << "the AT2 header's NPTS (" << npts << ") must be a whole number of values that the " << bytes_left
            << " bytes after the header can hold";
    Fail(path, 4, message.str());
  }
  RequireDt(dt, path + ":4", "the AT2 header's DT must be > 0");
  if (given_dt > 0.0 && std::abs(given_dt - dt) > 1e-9 * dt) {
    std::ostringstream message;
    message << "excitation.dt (" << given_dt << ") disagrees with the AT2 header's DT (" << dt
            << "); the header wins, so leave dt out or make them equal";
    Fail(path, 4, message.str());
  }
  RecordSamples record;
  record.dt = dt;
  record.values.reserve(static_cast<std::size_t>(npts));
  record.lines.reserve(static_cast<std::size_t>(npts));
  ScanRecordNumbers(text.data() + pos, text.data() + text.size(), 5, path, &record.values, static_cast<std::size_t>(-1),
                    &record.lines);
  if (static_cast<double>(record.values.size()) != npts) {
    Fail(path, 4, "the AT2 header says NPTS = " + std::to_string(static_cast<long>(npts)) + " but the file holds " +
                      std::to_string(record.values.size()) + " values");
  }
  RequireSamples(record, path);
  return record;
}

RecordSamples ParseCsvRecord(std::string_view text, const std::string& path, double given_dt) {
  std::istringstream in{std::string(text)};
  std::string line;
  std::size_t line_number = 0;
  int time_column = -1;
  int acc_column = -1;
  std::size_t columns = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells = SplitCsvLine(line);
    // A comma at the end of the header names no column: the rows are read as numbers, where it
    // adds none either.
    if (cells.size() > 1 && cells.back().empty()) cells.pop_back();
    for (std::size_t index = 0; index < cells.size(); ++index) {
      const std::string name = Lower(Trim(cells[index], " \t\""));
      if (name == "time") time_column = static_cast<int>(index);
      if (name == "acceleration") acc_column = static_cast<int>(index);
    }
    columns = cells.size();
    break;
  }
  if (time_column < 0 || acc_column < 0) {
    Fail(path, line_number, "a csv record needs a header naming the columns 'time' and 'acceleration'");
  }
  std::vector<double> times;
  std::vector<std::size_t> lines;
  RecordSamples record;
  while (std::getline(in, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos || line[0] == '#') continue;
    std::vector<std::string> cells = SplitCsvLine(line);
    if (cells.size() == columns + 1 && Trim(cells.back()).empty()) cells.pop_back();  // a trailing comma
    if (cells.size() != columns) {
      Fail(path, line_number, "expected " + std::to_string(columns) + " values, found " + std::to_string(cells.size()));
    }
    // One number per cell, read whole: "1.0.0" or "1-2" is not two values.
    std::vector<double> row(columns);
    for (std::size_t index = 0; index < columns; ++index) {
      const std::string cell = Trim(cells[index], " \t\"");
      const char* first = cell.data();
      const char* last = first + cell.size();
      if (first == last || ScanOneNumber(first, last, line_number, path, &row[index]) != last) {
        Fail(path, line_number, "column " + std::to_string(index + 1) + " must hold one number, read whole (got '" + cell + "')");
      }
    }
    times.push_back(row[time_column]);
    lines.push_back(line_number);
    record.values.push_back(row[acc_column]);
  }
  RequireSamples(record, path);
  record.lines = lines;
  record.dt = UniformTimeStep(times, lines, given_dt, path, "csv time column");
  return record;
}

RecordSamples ReadRecord(const std::string& path, RecordFormat format, double given_dt) {
  // Each thread reads its records into one buffer, so a batch of many files costs no fresh pages;
  // one larger than 64 MB is let go after it is parsed rather than held for the thread's life.
  thread_local TextFileBuffer buffer;
  struct Trim {
    TextFileBuffer* buffer;
    ~Trim() {
      if (buffer->capacity > (std::size_t{64} << 20)) *buffer = TextFileBuffer{};
    }
  } trim{&buffer};
  const std::string_view text = ReadTextFileInto(path, "record", &buffer);
  switch (format) {
    case RecordFormat::kColumn: return ParseColumnRecord(text, path, given_dt);
    case RecordFormat::kAt2: return ParseAt2Record(text, path, given_dt);
    case RecordFormat::kCsv: return ParseCsvRecord(text, path, given_dt);
    case RecordFormat::kKnet: return ParseKnetRecord(text, path, given_dt);
    case RecordFormat::kCosmos: return ParseCosmosRecord(text, path, given_dt);
    case RecordFormat::kTimeSeries: return ParseTimeSeriesRecord(text, path, given_dt);
  }
  throw InputError(path + ": unknown record format");
}

}  // namespace slidelab
