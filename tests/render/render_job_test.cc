// The frame clock and the animation's input rules.
#include "render/render_job.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>

#include "core/base/error.h"
#include "render/animation.h"
#include "tests/render/render_fixture.h"

namespace slidelab::render {
namespace {

TEST(FrameTimes, OneFrameEachOverFpsTimesSlowMotion) {
  const std::vector<double> times = FrameTimes(2.0, 3.0, 30.0, 4.0);
  ASSERT_EQ(times.size(), 121u);  // 1 s at 120 frames a simulated second, both ends
  EXPECT_DOUBLE_EQ(times.front(), 2.0);
  EXPECT_NEAR(times[1] - times[0], 1.0 / 120, 1e-15);
  EXPECT_NEAR(times.back(), 3.0, 1e-12);
}

TEST(FrameTimes, RejectsNonPositiveRates) {
  EXPECT_THAT([] { FrameTimes(0, 1, 0, 1); }, ::testing::ThrowsMessage<InputError>(::testing::HasSubstr("--fps must be a positive")));
  EXPECT_THAT([] { FrameTimes(0, 1, 30, -2); },
              ::testing::ThrowsMessage<InputError>(::testing::HasSubstr("--slow-motion must be a positive number (got -2)")));
}

TEST(Animation, RejectsAWindowOutsideTheRunsAndABadExaggeration) {
  const Result free = testing::ShortStudyRun("botero_romo_free");
  AnimationSettings settings;
  settings.from = 1.0;
  settings.to = 5.0;  // the run ends at 3 s
  EXPECT_THAT([&] { Animation({&free}, settings); },
              ::testing::ThrowsMessage<InputError>(::testing::HasSubstr("--from 1 --to 5: the window must satisfy")));
  settings.to = 2.0;
  settings.exaggeration = 0.0;
  EXPECT_THAT([&] { Animation({&free}, settings); },
              ::testing::ThrowsMessage<InputError>(::testing::HasSubstr("--exaggerate must be a positive number (got 0)")));
}

TEST(Animation, ExaggerationScalesSlidingAndDeformationNotTheTable) {
  const Result free = testing::ShortStudyRun("botero_romo_free");
  AnimationSettings settings;
  settings.from = 0.0;
  settings.to = 3.0;
  const Animation to_scale({&free}, settings);
  settings.exaggeration = 5.0;
  const Animation exaggerated({&free}, settings);
  const BodyPose a = to_scale.Pose(0, 2.2), b = exaggerated.Pose(0, 2.2);
  ASSERT_NE(a.sliding_disp, 0.0);
  EXPECT_DOUBLE_EQ(a.table_x, b.table_x);
  EXPECT_NEAR(b.base_x - b.table_x, 5 * (a.base_x - a.table_x), 1e-12);
  EXPECT_NEAR(b.plate_x[2] - b.base_x, 5 * (a.plate_x[2] - a.base_x), 1e-12);
  EXPECT_DOUBLE_EQ(a.sliding_disp, b.sliding_disp);  // the overlay shows the computed value
}

// The glyph quads of a tile's overlay (a fill or a line has u < 0) whose top lies in rows [top, bottom).
std::vector<OverlayVertex> Glyphs(const Overlay& overlay, int top, int bottom) {
  std::vector<OverlayVertex> glyphs;
  const auto& v = overlay.vertices();
  for (std::size_t i = 0; i + 5 < v.size(); i += 6) {
    if (v[i].u < 0 || v[i].y < top || v[i].y >= bottom) continue;
    glyphs.insert(glyphs.end(), v.begin() + i, v.begin() + i + 6);
  }
  return glyphs;
}

// A name longer than the panel used to run out of it over the scene (and out of the tile): it is
// shortened in the middle, so every glyph of the panel lies inside the panel.
TEST(Animation, ALongNameStaysInsideTheTextPanel) {
  Result free = testing::ShortStudyRun("botero_romo_free");
  Scenario renamed = *free.scenario;
  renamed.name = "botero_romo_free_at_a_very_long_name_indeed_to_see_where_it_ends_mu0.35";
  free.scenario = std::make_shared<const Scenario>(renamed);
  AnimationSettings settings;
  settings.to = 3.0;
  settings.width = 640;
  settings.height = 360;
  const Animation animation(std::vector<const Result*>{&free, &free}, settings);
  std::vector<TileDrawList> lists;
  animation.Compose(1.0, &lists);
  for (int i = 0; i < 2; ++i) {
    const PixelRect& panel = animation.tile(i).text_area;
    const auto glyphs = Glyphs(lists[i].overlay, panel.y, panel.y + panel.height);
    ASSERT_FALSE(glyphs.empty());
    float right = 0;
    for (const auto& g : glyphs) right = std::max(right, g.x);
    // Pixels, exact: glyph quads sit on whole pixels; the panel's right edge is its last column.
    EXPECT_LE(right, float(panel.x + panel.width)) << "tile " << i;
  }
}

// A failed run keeps its tile: no scene, the panel's name line, RUN FAILED and the reason inside
// the tile; the other tile is drawn as ever.
TEST(Animation, AFailedRunsTileShowsTheReasonInsteadOfAScene) {
  const Result free = testing::ShortStudyRun("botero_romo_free");
  AnimationSettings settings;
  settings.to = 3.0;
  settings.width = 640;
  settings.height = 360;
  const std::string reason = "physics engine result not valid at t = 0.512 s: the base is off the table or lifted "
                             "(normal force 0 on 3 of 5 rows)";
  const Animation animation({AnimationTile{&free, "", "", ""}, AnimationTile{nullptr, "bullet", "botero_romo_free", reason}},
                            settings);
  ASSERT_EQ(animation.tile_count(), 2);
  EXPECT_EQ(animation.tile(1).failure, reason);
  std::vector<TileDrawList> lists;
  animation.Compose(1.0, &lists);
  EXPECT_FALSE(lists[0].scene.empty());
  EXPECT_TRUE(lists[1].scene.empty());
  const PixelRect& tile = lists[1].viewport;
  const auto glyphs = Glyphs(lists[1].overlay, 0, tile.height);
  std::size_t printed = 0;  // characters of the reason and the two panel lines, spaces not drawn
  for (char c : reason + "bullet  botero_romo_free" + "RUN FAILED") printed += c != ' ';
  EXPECT_EQ(glyphs.size() / 6, printed) << "every character of the reason drawn once";
  for (const auto& g : glyphs) {
    EXPECT_GE(g.x, 0.0f);
    EXPECT_LE(g.x, float(tile.width));
    EXPECT_LE(g.y, float(animation.tile(1).chart_area.y));  // above where the chart would be
  }
  // Without any Result there is nothing to animate.
  EXPECT_THROW(Animation({AnimationTile{nullptr, "bullet", "botero_romo_free", reason}}, settings), InputError);
}

}  // namespace
}  // namespace slidelab::render
