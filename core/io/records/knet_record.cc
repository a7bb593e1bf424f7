// K-NET / KiK-net ASCII records (NIED): a 17-line header of "label value" lines, then counts.
#include <charconv>
#include <cmath>
#include <sstream>

#include "core/io/records/record_numbers.h"
#include "core/io/records/record_reader.h"

namespace slidelab {

namespace {

constexpr int kHeaderLines = 17;

// The value part of a header line "Label            value": what follows the label.
std::string_view AfterLabel(std::string_view line, std::string_view label) {
  std::string_view rest = line.substr(label.size());
  while (!rest.empty() && (rest.front() == ' ' || rest.front() == '\t')) rest.remove_prefix(1);
  while (!rest.empty() && (rest.back() == '\r' || rest.back() == ' ')) rest.remove_suffix(1);
  return rest;
}

bool LeadingNumber(std::string_view text, double* value, std::string_view* rest) {
  auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), *value);
  if (error != std::errc() || end == text.data()) return false;
  *rest = text.substr(end - text.data());
  return std::isfinite(*value);
}

}  // namespace

RecordSamples ParseKnetRecord(std::string_view text, const std::string& path, double given_dt) {
  std::size_t pos = 0;
  double frequency = 0.0;
  double scale = 0.0;
  std::size_t frequency_line = 0;
  std::size_t scale_line = 0;
  for (std::size_t line = 1; line <= kHeaderLines; ++line) {
    const std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) {
      FailRecordAt(path, line, "a K-NET file needs 17 header lines (Origin Time ... Memo.) before the counts");
    }
    const std::string_view header = text.substr(pos, end - pos);
    pos = end + 1;
    std::string_view rest;
    if (header.starts_with("Sampling Freq(Hz)")) {
      frequency_line = line;
      const std::string_view value = AfterLabel(header, "Sampling Freq(Hz)");
      if (!LeadingNumber(value, &frequency, &rest) || !(frequency > 0.0)) {
        FailRecordAt(path, line, "Sampling Freq(Hz) must be a number > 0 such as '100Hz' (got '" + std::string(value) + "')");
      }
    } else if (header.starts_with("Scale Factor")) {
      // "3920(gal)/6182761": gal per count is the numerator over the denominator.
      scale_line = line;
      const std::string_view value = AfterLabel(header, "Scale Factor");
      double numerator = 0.0;
      double denominator = 0.0;
      std::string_view after_denominator;
      const bool ok = LeadingNumber(value, &numerator, &rest) && rest.starts_with("(gal)/") &&
                      LeadingNumber(rest.substr(6), &denominator, &after_denominator) && denominator != 0.0;
      if (!ok) FailRecordAt(path, line, "Scale Factor must read like '7845(gal)/8223790' (got '" + std::string(value) + "')");
      scale = numerator / denominator;
      if (!std::isfinite(scale)) FailRecordAt(path, line, "Scale Factor overflows (got '" + std::string(value) + "')");
    }
  }
  if (frequency_line == 0) FailRecordAt(path, 0, "the K-NET header has no 'Sampling Freq(Hz)' line");
  if (scale_line == 0) FailRecordAt(path, 0, "the K-NET header has no 'Scale Factor' line");
  RecordSamples record;
  record.dt = 1.0 / frequency;
  record.units = RecordUnits::kGal;
  if (given_dt > 0.0 && std::abs(given_dt - record.dt) > 1e-9 * record.dt) {
    std::ostringstream message;
    message << "excitation.dt (" << given_dt << ") disagrees with the header's sampling frequency (" << frequency
            << " Hz, dt " << record.dt << " s); leave dt out or make them equal";
    FailRecordAt(path, frequency_line, message.str());
  }
  record.values.reserve((text.size() - pos) / 8);
  record.lines.reserve((text.size() - pos) / 8);
  ScanRecordNumbers(text.data() + pos, text.data() + text.size(), kHeaderLines + 1, path, &record.values,
                    static_cast<std::size_t>(-1), &record.lines);
  if (record.values.empty()) FailRecordAt(path, 0, "the record holds no acceleration values");
  // Counts times the scale factor, minus the mean: the counts carry the logger's offset. The mean is
  // updated as it goes, so a sum of large values cannot overflow where the values and mean do not.
  double mean = 0.0;
  for (std::size_t i = 0; i < record.values.size(); ++i) {
    const double count = record.values[i];
    record.values[i] *= scale;
    if (!std::isfinite(record.values[i])) {
      std::ostringstream message;
      message << "the count " << count << " times the Scale Factor (" << scale << " gal per count, line " << scale_line
              << ") is beyond the largest number (overflow)";
      FailRecordAt(path, record.lines[i], message.str());
    }
    mean += (record.values[i] - mean) / static_cast<double>(i + 1);
  }
  for (std::size_t i = 0; i < record.values.size(); ++i) {
    record.values[i] -= mean;
    if (!std::isfinite(record.values[i])) {
      FailRecordAt(path, record.lines[i], "the value minus the record's mean is beyond the largest number (overflow)");
    }
  }
  return record;
}

}  // namespace slidelab
