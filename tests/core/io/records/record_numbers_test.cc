// RecordFromChars, the readers' number parser, against std::from_chars: the same double (to the
// bit) and the same end on the forms records print and on the edges of its inline path.
#include "core/io/records/record_numbers.h"

#include <gtest/gtest.h>

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace slidelab {
namespace {

void ExpectSameAsFromChars(const std::string& text) {
  double ours = -1.0, theirs = -1.0;
  const auto [our_end, our_error] = RecordFromChars(text.data(), text.data() + text.size(), &ours);
  const auto [their_end, their_error] = std::from_chars(text.data(), text.data() + text.size(), theirs);
  ASSERT_EQ(our_error == std::errc(), their_error == std::errc()) << text;
  if (their_error != std::errc()) return;
  EXPECT_EQ(our_end - text.data(), their_end - text.data()) << text;
  EXPECT_EQ(std::bit_cast<std::uint64_t>(ours), std::bit_cast<std::uint64_t>(theirs)) << text;
}

TEST(RecordFromChars, TheEdgesOfTheInlinePath) {
  for (const char* text :
       {"0", "-0", "0.0", "-0.000E+00", "1.", ".5", "-.5", ".", "-", "e5", "1e", "1e+", "1E-x", "1e5", "1E22", "1e23",
        "1e-22", "1e-23", "4.5e-22", "9007199254740992", "9007199254740993", "-9007199254740993e-5",
        "1234567890123456789", "12345678901234567890", "0.1234567890123456789", "0000000000000000000001",
        "1e0000000000000000000001", "1e999", "1e-999", "1.5e308", "2.5e-320", "0.3000000E-01-0.4000000E-01",
        "1.0.0", "1-2", "0.5+0.5", "  1", "+1", "nan", "inf", "0x10", "1,5", "7845(gal)", "-1.234567E-02\n"}) {
    ExpectSameAsFromChars(text);
  }
}

// Numbers as record files print them (%E, %f, %g at several precisions, leading zeros) from a
// fixed pseudo-random sequence: 200,000 of them.
TEST(RecordFromChars, PrintedNumbersOfEveryMagnitude) {
  std::uint64_t state = 12345;
  auto next = [&] {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return state >> 11;
  };
  const char* formats[] = {"%.6E", "%.5E", "%.7E", "%.9f", "%.4f", "%g", "%.15g", "%.16g", "%.17g", "%.3e", "%.0f"};
  char buffer[64];
  for (int i = 0; i < 200000; ++i) {
    const double unit = static_cast<double>(next()) / 9007199254740992.0 - 0.5;
    const int decade = static_cast<int>(next() % 60) - 30;
    const double value = unit * std::pow(10.0, decade);
    std::snprintf(buffer, sizeof buffer, formats[next() % std::size(formats)], value);
    ExpectSameAsFromChars(buffer);
    if (HasFailure()) return;
  }
}

// The digits are read eight characters at a time where eight remain before the end: runs of every
// length from 0 to 20 before and after the point, ended by the end of the text or by a character
// on either side of '0'..'9' (the bytes where a word-wide digit test could go wrong: '/' and ':',
// and bytes with the high bit set), each as the whole text and again with seven characters after it
// (short runs near the end go digit by digit, the rest eight at a time).
TEST(RecordFromChars, DigitRunsOfEveryLengthAndEnd) {
  const std::string digits = "31415926535897932384";
  const char* ends[] = {"", "E-02", " ", ",", "/", ":", "\x7f", "\x80", "\xff", "\n1"};
  for (int integer = 0; integer <= 20; ++integer) {
    for (int fraction = -1; fraction <= 20; ++fraction) {  // -1: no point
      std::string number = digits.substr(0, integer);
      if (fraction >= 0) {
        number += '.';
        number += digits.substr(20 - fraction, fraction);
      }
      for (const char* end : ends) {
        std::string text = number;
        text.append(end);
        ExpectSameAsFromChars(text);
        std::string negative(1, '-');
        negative.append(text);
        negative.append(7, '0');  // eight characters or more past the number
        ExpectSameAsFromChars(negative);
        if (HasFailure()) return;
      }
    }
  }
}

}  // namespace
}  // namespace slidelab
