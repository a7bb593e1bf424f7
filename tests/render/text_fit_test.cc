// Text made to fit the panel: names shortened in their middle, messages wrapped at spaces.
#include "render/text_fit.h"

#include <gtest/gtest.h>

namespace slidelab::render {
namespace {

TEST(Ellipsize, KeepsWhatFitsAndBothEndsOfWhatDoesNot) {
  EXPECT_EQ(Ellipsize("botero_romo_free", 30), "botero_romo_free");
  const std::string name = "botero_romo_free_with_a_much_longer_name_mu0.35";
  const std::string fitted = Ellipsize(name, 20);
  EXPECT_EQ(fitted.size(), 20u);
  EXPECT_EQ(fitted, "botero_ro...e_mu0.35");
  EXPECT_EQ(fitted.substr(0, 9), name.substr(0, 9));
  EXPECT_EQ(fitted.substr(fitted.size() - 8), name.substr(name.size() - 8));  // the distinguishing tail
  EXPECT_EQ(Ellipsize("abcdef", 3), "abc");
}

TEST(WrapText, BreaksAtSpacesWithinTheWidth) {
  const auto lines = WrapText("physics engine result not valid at t = 0.5 s: the base is off the table", 20, 10);
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[0], "physics engine");
  EXPECT_EQ(lines[1], "result not valid at");
  EXPECT_EQ(lines[2], "t = 0.5 s: the base");
  EXPECT_EQ(lines[3], "is off the table");
  for (const auto& line : lines) EXPECT_LE(line.size(), 20u);
}

TEST(WrapText, CutsALongWordAndEllipsizesWhatDoesNotFit) {
  const auto cut = WrapText("abcdefghijklmnopqrstuvwxyz", 10, 5);
  ASSERT_EQ(cut.size(), 3u);
  EXPECT_EQ(cut[0], "abcdefghij");
  EXPECT_EQ(cut[2], "uvwxyz");
  const auto two = WrapText("one two three four five six seven eight", 10, 2);
  ASSERT_EQ(two.size(), 2u);
  EXPECT_EQ(two[0], "one two");
  EXPECT_EQ(two[1], "three f...");
  EXPECT_TRUE(WrapText("", 10, 3).empty());
}

}  // namespace
}  // namespace slidelab::render
