#include "core/io/records/record_numbers.h"

#include <charconv>
#include <cmath>
#include <sstream>

#include "core/base/error.h"

namespace slidelab {

namespace {

bool IsSeparator(char c) { return c == ' ' || c == '\t' || c == '\r' || c == ','; }

std::string Excerpt(const char* first, const char* last) {
  const char* end = first;
  while (end < last && !IsSeparator(*end) && *end != '\n' && end - first < 24) ++end;
  std::string quoted(1, '\'');
  quoted.append(first, end);
  quoted += '\'';
  return quoted;
}

}  // namespace

void FailRecordAt(const std::string& path, std::size_t line, const std::string& rule) {
  throw InputError(path + (line ? ":" + std::to_string(line) : std::string()) + ": " + rule);
}

const char* ScanRecordNumbers(const char* first, const char* last, std::size_t line, const std::string& path,
                              std::vector<double>* out, std::size_t limit, std::vector<std::size_t>* lines) {
  while (first < last) {
    const char c = *first;
    if (c == '\n') {
      ++line;
      ++first;
      continue;
    }
    if (IsSeparator(c)) {
      ++first;
      continue;
    }
    if (out->size() >= limit) return first;
    if (c == '+') ++first;
    double value = 0.0;
    auto [end, error] = RecordFromChars(first, last, &value);
    if (error != std::errc() || end == first) FailRecordAt(path, line, "not a number: " + Excerpt(first, last));
    if (!std::isfinite(value)) FailRecordAt(path, line, "not a finite number: " + Excerpt(first, last));
    out->push_back(value);
    if (lines) lines->push_back(line);
    first = end;
  }
  return last;
}

std::string QuotedRecordLine(const char* first, const char* last) {
  const std::size_t length = static_cast<std::size_t>(last - first);
  const std::size_t shown = length < 40 ? length : 40;
  return "'" + std::string(first, shown) + (shown < length ? "...'" : "'");
}

const char* ScanOneNumber(const char* first, const char* last, std::size_t line, const std::string& path, double* value) {
  while (first < last && (*first == ' ' || *first == '\t')) ++first;
  const char* start = first;
  if (first < last && *first == '+') ++first;
  auto [end, error] = RecordFromChars(first, last, value);
  if (error != std::errc() || end == first) FailRecordAt(path, line, "not a number: " + Excerpt(start, last));
  if (!std::isfinite(*value)) FailRecordAt(path, line, "not a finite number: " + Excerpt(start, last));
  return end;
}

double UniformTimeStep(const std::vector<double>& times, const std::vector<std::size_t>& lines, double given_dt,
                       const std::string& path, const std::string& column) {
  if (times.size() < 2) {
    FailRecordAt(path, lines.empty() ? 0 : lines.back(), "the " + column + " needs at least two rows to give its time step");
  }
  const double dt = (times.back() - times.front()) / static_cast<double>(times.size() - 1);
  if (!(dt > 0.0) || !std::isfinite(dt)) FailRecordAt(path, lines.back(), "the " + column + " must increase");
  for (std::size_t i = 0; i < times.size(); ++i) {
    const double expected = times.front() + static_cast<double>(i) * dt;
    if (std::abs(times[i] - expected) > 0.01 * dt) {
      std::ostringstream message;
      message << "the " << column << " is not uniform within 1 % of a step: time " << times[i]
              << " s where a uniform step of " << dt << " s puts " << expected << " s";
      FailRecordAt(path, lines[i], message.str());
    }
  }
  if (given_dt > 0.0 && std::abs(given_dt - dt) > 0.01 * dt) {
    std::ostringstream message;
    message << "excitation.dt (" << given_dt << ") disagrees with the " << column << "'s step (" << dt
            << "); leave dt out or make them equal";
    FailRecordAt(path, 0, message.str());
  }
  return dt;
}

}  // namespace slidelab
