#pragma once
// The number scanner the record readers share: from_chars over text in memory (no iostreams), numbers
// separated by blanks or commas or running into each other as fixed-width Fortran fields do.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace slidelab {

// Throws InputError "path:line: rule" (no line when `line` is 0).
[[noreturn]] void FailRecordAt(const std::string& path, std::size_t line, const std::string& rule);

// Appends every number in [first, last) to *out. `line` is the line number of `first`; newlines in
// the range advance it, so an error names the line of the bad value. Stops early (returning the
// position reached) once out->size() reaches `limit`; returns `last` otherwise. When `lines` is given,
// the line of each number is appended to it.
const char* ScanRecordNumbers(const char* first, const char* last, std::size_t line, const std::string& path,
                              std::vector<double>* out, std::size_t limit = static_cast<std::size_t>(-1),
                              std::vector<std::size_t>* lines = nullptr);

// Reads the one number that [first, last) starts with (after blanks; a leading '+' allowed) into
// *value and returns the position after it. Throws "path:line: not a number: 'x'" when none starts
// there and "not a finite number" for nan or inf.
const char* ScanOneNumber(const char* first, const char* last, std::size_t line, const std::string& path, double* value);

// [first, last) quoted for a message, cut after 40 characters.
std::string QuotedRecordLine(const char* first, const char* last);

// Calls visit(first, last, line) for each line of `text` that holds more than blanks, with
// [first, last) the line without its leading and trailing blanks (spaces, tabs, '\r').
template <typename Visit>
void ForEachRecordLine(std::string_view text, Visit visit) {
  auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r'; };
  const char* position = text.data();
  const char* const end = position + text.size();
  for (std::size_t line = 1; position < end; ++line) {
    const char* line_end = position;
    while (line_end < end && *line_end != '\n') ++line_end;
    const char* first = position;
    const char* last = line_end;
    while (first < last && blank(*first)) ++first;
    while (last > first && blank(last[-1])) --last;
    position = line_end == end ? end : line_end + 1;
    if (first != last) visit(first, last, line);
  }
}

// The step of a time column that must be uniform: (last - first) / (n - 1). A time more than 1 % of
// a step from first + i step (a printed column carries rounding; more is not uniform sampling) is an
// error naming its line (`lines[i]` is the file line of times[i]); so is a column that does not
// increase, fewer than two rows, and a given dt (> 0) more than 1 % of a step from it. `column`
// names the time column in messages.
double UniformTimeStep(const std::vector<double>& times, const std::vector<std::size_t>& lines, double given_dt,
                       const std::string& path, const std::string& column);

}  // namespace slidelab
