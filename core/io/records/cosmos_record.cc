// COSMOS V2 records (COSMOS Strong-Motion Data Format, volume 2: processed acceleration, velocity and
// displacement). Only the first data block, the acceleration, is read.
#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <sstream>

#include "core/io/records/record_numbers.h"
#include "core/io/records/record_reader.h"

namespace slidelab {

namespace {

constexpr std::size_t kSamplingIntervalEntry = 34;  // real-header entry (from 1): sampling interval, s

// Walks the text line by line, counting lines for messages.
class LineCursor {
 public:
  explicit LineCursor(std::string_view text) : text_(text) {}
  bool Next(std::string_view* line) {
    if (pos_ >= text_.size()) return false;
    std::size_t end = text_.find('\n', pos_);
    if (end == std::string_view::npos) end = text_.size();
    *line = text_.substr(pos_, end - pos_);
    if (!line->empty() && line->back() == '\r') line->remove_suffix(1);
    pos_ = end + 1;
    ++number_;
    return true;
  }
  std::size_t number() const { return number_; }
  std::size_t position() const { return pos_; }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  std::size_t number_ = 0;
};

std::string Lower(std::string_view text) {
  std::string out(text);
  std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return std::tolower(c); });
  return out;
}

long LeadingCount(std::string_view line) {
  while (!line.empty() && line.front() == ' ') line.remove_prefix(1);
  long value = -1;
  auto [end, error] = std::from_chars(line.data(), line.data() + line.size(), value);
  (void)end;
  return error == std::errc() ? value : -1;
}

// Reads `count` numbers from the lines after a "N ... values follow" line.
std::vector<double> ReadHeaderValues(LineCursor* cursor, long count, const std::string& path) {
  std::vector<double> values;
  std::string_view line;
  while (static_cast<long>(values.size()) < count) {
    if (!cursor->Next(&line)) FailRecordAt(path, cursor->number(), "the COSMOS header ends before its values do");
    ScanRecordNumbers(line.data(), line.data() + line.size(), cursor->number(), path, &values);
  }
  return values;
}

// "Format=(8F10.5)" -> fields per line and their width.
bool ParseFixedFormat(std::string_view lower_line, int* per_line, int* width) {
  std::size_t at = lower_line.find("format");
  if (at == std::string_view::npos) return false;
  at = lower_line.find('(', at);
  if (at == std::string_view::npos) return false;
  const char* p = lower_line.data() + at + 1;
  const char* end = lower_line.data() + lower_line.size();
  auto [after_count, count_error] = std::from_chars(p, end, *per_line);
  if (count_error != std::errc()) {
    *per_line = 1;
    after_count = p;
  }
  if (after_count >= end || (*after_count != 'f' && *after_count != 'e' && *after_count != 'g')) return false;
  auto [after_width, width_error] = std::from_chars(after_count + 1, end, *width);
  (void)after_width;
  return width_error == std::errc() && *width > 0 && *per_line > 0;
}

std::optional<RecordUnits> UnitsOf(std::string_view lower_line) {
  const std::size_t at = lower_line.find("units=");
  if (at == std::string_view::npos) return std::nullopt;
  std::string_view unit = lower_line.substr(at + 6);
  while (!unit.empty() && unit.front() == ' ') unit.remove_prefix(1);
  if (unit.starts_with("cm/s")) return RecordUnits::kGal;
  if (unit.starts_with("m/s")) return RecordUnits::kMetersPerSecondSquared;
  if (unit.starts_with("g") && (unit.size() == 1 || !std::isalpha(static_cast<unsigned char>(unit[1])))) return RecordUnits::kG;
  return std::nullopt;
}

}  // namespace

RecordSamples ParseCosmosRecord(std::string_view text, const std::string& path, double given_dt) {
  LineCursor cursor(text);
  std::string_view line;
  double dt = 0.0;
  std::size_t real_header_line = 0;
  long npts = -1;
  std::size_t npts_line = 0;
  int per_line = 0;
  int width = 0;
  RecordSamples record;
  // Header blocks, each introduced by a line that says how many values or lines follow; then the
  // acceleration block's descriptor line.
  while (cursor.Next(&line)) {
    const std::string lower = Lower(line);
    if (lower.find("integer-header values follow") != std::string::npos) {
      ReadHeaderValues(&cursor, LeadingCount(line), path);
    } else if (lower.find("real-header values follow") != std::string::npos) {
      real_header_line = cursor.number();
      const std::vector<double> reals = ReadHeaderValues(&cursor, LeadingCount(line), path);
      if (reals.size() >= kSamplingIntervalEntry) dt = reals[kSamplingIntervalEntry - 1];
    } else if (lower.find("comment line(s) follow") != std::string::npos) {
      const long count = LeadingCount(line);
      const std::size_t count_line = cursor.number();
      for (long i = 0; i < count; ++i) {
        if (!cursor.Next(&line)) {
          FailRecordAt(path, count_line, "says " + std::to_string(count) + " comment lines follow but the file ends after " +
                                             std::to_string(i));
        }
      }
    } else if (lower.find("acceleration pts") != std::string::npos) {
      npts = LeadingCount(line);
      npts_line = cursor.number();
      if (npts <= 0) FailRecordAt(path, cursor.number(), "the point count before 'acceleration pts' must be > 0");
      if (!ParseFixedFormat(lower, &per_line, &width)) {
        FailRecordAt(path, cursor.number(), "the data line must give its Fortran format, e.g. 'Format=(8F10.5)'");
      }
      record.units = UnitsOf(lower);
      if (!record.units) {
        FailRecordAt(path, cursor.number(), "the data line's units must be cm/sec2, m/sec2 or g (got '" + std::string(line) + "')");
      }
      break;
    }
  }
  if (npts < 0) FailRecordAt(path, 0, "no 'acceleration pts' data line: not a COSMOS V2 acceleration file");
  if (real_header_line == 0) FailRecordAt(path, 0, "no 'Real-header values follow' block: the time step is in it");
  if (!(dt > 0.0) || !std::isfinite(dt)) {
    FailRecordAt(path, real_header_line, "real-header entry 34 (sampling interval, s) must be > 0 (got " + std::to_string(dt) + ")");
  }
  if (given_dt > 0.0 && std::abs(given_dt - dt) > 1e-9 * dt) {
    std::ostringstream message;
    message << "excitation.dt (" << given_dt << ") disagrees with the COSMOS header's sampling interval (" << dt
            << "); leave dt out or make them equal";
    FailRecordAt(path, real_header_line, message.str());
  }
  record.dt = dt;
  // A value takes at least a character: a count past the bytes left is a bad header, refused before
  // anything is reserved for it.
  const std::size_t bytes_left = text.size() - std::min(cursor.position(), text.size());
  if (static_cast<unsigned long>(npts) > bytes_left + 1) {
    FailRecordAt(path, npts_line, "the data line says " + std::to_string(npts) + " acceleration pts, more than the " +
                                      std::to_string(bytes_left) + " bytes after it can hold");
  }
  record.values.reserve(npts);
  // Fixed-width fields: values may fill their field and touch their neighbours.
  while (static_cast<long>(record.values.size()) < npts) {
    if (!cursor.Next(&line)) {
      FailRecordAt(path, cursor.number(), "the data line says " + std::to_string(npts) + " acceleration pts but the file ends after " +
                                              std::to_string(record.values.size()));
    }
    for (std::size_t at = 0; at < line.size() && static_cast<long>(record.values.size()) < npts; at += width) {
      std::string_view field = line.substr(at, width);
      while (!field.empty() && field.front() == ' ') field.remove_prefix(1);
      while (!field.empty() && field.back() == ' ') field.remove_suffix(1);
      if (field.empty()) continue;
      if (field.front() == '+') field.remove_prefix(1);
      double value = 0.0;
      auto [end, error] = std::from_chars(field.data(), field.data() + field.size(), value);
      if (error != std::errc() || end != field.data() + field.size() || !std::isfinite(value)) {
        FailRecordAt(path, cursor.number(), "a " + std::to_string(width) + "-character field must hold one finite number (got '" +
                                                std::string(field) + "')");
      }
      record.values.push_back(value);
      record.lines.push_back(cursor.number());
    }
  }
  return record;
}

}  // namespace slidelab
