#pragma once
// The number scanner the record readers share: from_chars over text in memory (no iostreams), numbers
// separated by blanks or commas or running into each other as fixed-width Fortran fields do.

#include <bit>
#include <charconv>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

namespace slidelab {

// std::from_chars for a double at `first` (no leading '+'), with the common case done inline first:
// up to 19 digits with an optional point and exponent whose value is m x 10^k with m <= 2^53 and
// |k| <= 22, where one multiplication or division of two exact doubles rounds correctly (Clinger's
// fast path), so the result is the same double from_chars gives; anything else goes to from_chars.
inline std::from_chars_result RecordFromChars(const char* first, const char* last, double* value);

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

namespace record_numbers_detail {

inline constexpr double kExactPowersOfTen[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                                        1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

inline constexpr std::uint64_t kPowersOfTenInteger[] = {1, 10, 100, 1000, 10000, 100000, 1000000, 10000000, 100000000};

inline bool IsDigit(char c) { return static_cast<unsigned>(c - '0') < 10u; }

static_assert(std::endian::native == std::endian::little, "EightDigitRun reads the first character as the low byte");

// The run of digits that the 8 bytes at p start with: their count (0 to 8), and their value into
// *value. Eight characters at once in one 64-bit word (SWAR), as printed records hold 6 to 8
// digits a number: a byte is a digit when subtracting '0' leaves it below 10 (a byte before the
// first non-digit borrows nothing, so the first non-digit is always seen; what follows it is
// shifted out). Needs 8 readable bytes at p.
inline int EightDigitRun(const char* p, std::uint64_t* value) {
  std::uint64_t chunk;
  std::memcpy(&chunk, p, 8);
  const std::uint64_t digits = chunk - 0x3030303030303030u;
  const std::uint64_t not_digit = (digits | (digits + 0x7676767676767676u)) & 0x8080808080808080u;
  const int count = not_digit == 0 ? 8 : std::countr_zero(not_digit) / 8;
  if (count == 0) return 0;
  // The run into the word's top bytes, zeros (leading zero digits) below: then the usual
  // pairwise combination (2, 4, then 8 digits) gives its value.
  std::uint64_t v = digits << (8 * (8 - count));
  v = (v * 10) + (v >> 8);
  v = (((v & 0x000000FF000000FFu) * 0x000F424000000064u) + (((v >> 16) & 0x000000FF000000FFu) * 0x0000271000000001u)) >> 32;
  *value = static_cast<std::uint32_t>(v);
  return count;
}

// Appends the digits at p to *mantissa (wrapping past 19 digits, which the caller rejects), counting
// them in *digits; returns the position after them.
inline const char* ScanDigits(const char* p, const char* last, std::uint64_t* mantissa, int* digits) {
  while (last - p >= 8) {
    std::uint64_t run = 0;
    const int count = EightDigitRun(p, &run);
    *mantissa = *mantissa * kPowersOfTenInteger[count] + run;
    *digits += count;
    p += count;
    if (count < 8) return p;
  }
  for (; p < last && IsDigit(*p); ++p, ++*digits) *mantissa = *mantissa * 10 + static_cast<unsigned>(*p - '0');
  return p;
}

// The fast path of RecordFromChars: the position after the number, or nullptr when it is not one
// the path takes (from_chars then decides).
inline const char* ExactDecimal(const char* p, const char* last, double* value) {
  const bool negative = p < last && *p == '-';
  if (negative) ++p;
  std::uint64_t mantissa = 0;
  int digits = 0;
  int exponent = 0;
  // A printed record's integer part is often one digit (%E): that one alone, then any more (counts,
  // %f) and the fraction eight at a time.
  if (p < last && IsDigit(*p)) {
    mantissa = static_cast<unsigned>(*p - '0');
    digits = 1;
    ++p;
    if (p < last && IsDigit(*p)) p = ScanDigits(p, last, &mantissa, &digits);
  }
  if (p < last && *p == '.') {
    const int integer_digits = digits;
    p = ScanDigits(p + 1, last, &mantissa, &digits);
    exponent -= digits - integer_digits;
  }
  if (digits == 0 || digits > 19) return nullptr;  // 19 digits cannot overflow 64 bits
  if (p < last && (*p == 'e' || *p == 'E')) {
    const char* e = p + 1;
    const bool negative_exponent = e < last && *e == '-';
    if (e < last && (*e == '-' || *e == '+')) ++e;
    const char* const exponent_start = e;
    int written = 0;
    for (; e < last && IsDigit(*e) && written < 1000; ++e) written = written * 10 + (*e - '0');
    if (e == exponent_start || (e < last && IsDigit(*e))) return nullptr;
    exponent += negative_exponent ? -written : written;
    p = e;
  }
  if (mantissa > (std::uint64_t{1} << 53) || exponent < -22 || exponent > 22) return nullptr;
  const double exact = static_cast<double>(mantissa);
  const double magnitude = exponent < 0 ? exact / kExactPowersOfTen[-exponent] : exact * kExactPowersOfTen[exponent];
  *value = negative ? -magnitude : magnitude;
  return p;
}

}  // namespace record_numbers_detail

// Inline, as the readers call it once a value.
inline std::from_chars_result RecordFromChars(const char* first, const char* last, double* value) {
  if (const char* end = record_numbers_detail::ExactDecimal(first, last, value)) return {end, std::errc()};
  return std::from_chars(first, last, *value);
}

}  // namespace slidelab
