// Frames drawn from results show what the channels say: the plates where they are, and between two
// instants only what moved changes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include <numbers>

#include "core/io/scenario_loader.h"
#include "engines/api/engine_registry.h"
#include "engines/builtin_engines.h"
#include "render/animation.h"
#include "render/frame_renderer.h"
#include "render/lighting.h"
#include "tests/render/render_fixture.h"

namespace slidelab::render {
namespace {

using testing::ShortStudyRun;
using testing::TestContext;

struct Frames {
  Frames() : fixed(ShortStudyRun("botero_romo_fixed")), free(ShortStudyRun("botero_romo_free")) {
    AnimationSettings settings;
    settings.width = 640;
    settings.height = 360;
    settings.from = 0.0;
    settings.to = 3.0;
    animation = std::make_unique<Animation>(std::vector<const Result*>{&fixed, &free}, settings);
    renderer = std::make_unique<FrameRenderer>(TestContext(), settings.width, settings.height, 4);
  }
  Image Draw(double t) {
    std::vector<TileDrawList> tiles;
    animation->Compose(t, &tiles);
    renderer->Draw(tiles);
    Image image;
    renderer->ReadBack(&image);
    return image;
  }
  Result fixed, free;
  std::unique_ptr<Animation> animation;
  std::unique_ptr<FrameRenderer> renderer;
};

// Colour without brightness: lighting scales a diffuse surface's colour, it does not change its hue.
std::array<double, 3> Chromaticity(double r, double g, double b) {
  const double sum = r + g + b;
  return {r / sum, g / sum, b / sum};
}

double ChromaticityDistance(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return std::max({std::abs(a[0] - b[0]), std::abs(a[1] - b[1]), std::abs(a[2] - b[2])});
}

TEST(RenderScene, PixelAtEachPlateCentreHasThePlateColour) {
  Frames frames;
  const double t = 2.2;  // the free body is sliding then, its plates displaced
  const Image image = frames.Draw(t);
  const auto plate = Chromaticity(Palette::kPlate[0], Palette::kPlate[1], Palette::kPlate[2]);
  const auto base = Chromaticity(Palette::kBase[0], Palette::kBase[1], Palette::kBase[2]);
  for (int tile = 0; tile < frames.animation->tile_count(); ++tile) {
    const Scenario& scenario = *frames.animation->tile(tile).result->scenario;
    const BodyPose pose = frames.animation->Pose(tile, t);
    for (std::size_t i = 0; i < scenario.body.plates.size(); ++i) {
      // The centre of the plate's top face.
      const Eigen::Vector3d centre(pose.plate_x[i], 0.0,
                                   PlateCentreZ(scenario, static_cast<int>(i)) + scenario.body.plates[i].thickness / 2);
      const Eigen::Vector2d pixel = frames.animation->ToPixel(tile, centre);
      const std::uint8_t* rgb = image.pixel(static_cast<int>(pixel.x()), static_cast<int>(pixel.y()));
      const auto seen = Chromaticity(rgb[0] + 0.5, rgb[1] + 0.5, rgb[2] + 0.5);
      // 0.03 in chromaticity: 8-bit rounding of a dim channel and the weak white specular stay well
      // inside it; the next colour in the palette (the base, blue) is 0.5 away.
      EXPECT_LT(ChromaticityDistance(seen, plate), 0.03)
          << "tile " << tile << " plate " << i + 1 << " at pixel (" << pixel.x() << ", " << pixel.y() << ") is "
          << int(rgb[0]) << "," << int(rgb[1]) << "," << int(rgb[2]);
      EXPECT_GT(ChromaticityDistance(seen, base), 0.3);
    }
  }
}

// The pixel rectangle (frame pixels) that holds a world box's projection, widened by `margin`.
PixelRect ProjectedRect(const Animation& animation, int tile, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                        int margin) {
  double x0 = 1e9, y0 = 1e9, x1 = -1e9, y1 = -1e9;
  for (int c = 0; c < 8; ++c) {
    const Eigen::Vector3d corner(c & 1 ? hi.x() : lo.x(), c & 2 ? hi.y() : lo.y(), c & 4 ? hi.z() : lo.z());
    const Eigen::Vector2d p = animation.ToPixel(tile, corner);
    x0 = std::min(x0, p.x());
    x1 = std::max(x1, p.x());
    y0 = std::min(y0, p.y());
    y1 = std::max(y1, p.y());
  }
  return {int(std::floor(x0)) - margin, int(std::floor(y0)) - margin, int(std::ceil(x1 - x0)) + 2 * margin,
          int(std::ceil(y1 - y0)) + 2 * margin};
}

// Everything that moves in a tile at time t: the table, and the body (base, rods, plates).
std::vector<PixelRect> MovingRects(const Animation& animation, int tile, double t) {
  const TileLayout& layout = animation.tile(tile);
  const Scenario& scenario = *layout.result->scenario;
  const BodyPose pose = animation.Pose(tile, t);
  const Stage& stage = layout.stage;
  double body_x0 = pose.base_x - scenario.body.base.size[0] / 2, body_x1 = pose.base_x + scenario.body.base.size[0] / 2;
  double top = BaseTopZ(scenario);
  for (std::size_t i = 0; i < pose.plate_x.size(); ++i) {
    body_x0 = std::min(body_x0, pose.plate_x[i] - scenario.body.plates[i].radius);
    body_x1 = std::max(body_x1, pose.plate_x[i] + scenario.body.plates[i].radius);
    top = std::max(top, PlateCentreZ(scenario, int(i)) + scenario.body.plates[i].thickness);
  }
  const double half_width = std::max(scenario.body.base.size[1] / 2, scenario.body.plates.back().radius);
  // 3 pixels: anti-aliased edges blend into their neighbours.
  return {ProjectedRect(animation, tile, {pose.table_x - stage.table_length / 2, -stage.table_width / 2, -stage.table_thickness},
                        {pose.table_x + stage.table_length / 2, stage.table_width / 2, 0.0}, 3),
          ProjectedRect(animation, tile, {body_x0, -half_width, 0.0}, {body_x1, half_width, top}, 3)};
}

TEST(RenderScene, BetweenTwoFramesOnlyWhatMovedChanges) {
  Frames frames;
  const double t1 = 1.6, t2 = 2.0;
  const Image a = frames.Draw(t1), b = frames.Draw(t2);
  const Animation& animation = *frames.animation;
  int changed_on_body = 0, changed_elsewhere = 0, checked_elsewhere = 0;
  for (int tile = 0; tile < animation.tile_count(); ++tile) {
    const TileLayout& layout = animation.tile(tile);
    std::vector<PixelRect> moving = MovingRects(animation, tile, t1);
    const std::vector<PixelRect> later = MovingRects(animation, tile, t2);
    moving.insert(moving.end(), later.begin(), later.end());
    const PixelRect& v = layout.viewport;
    for (int y = v.y; y < v.y + v.height; ++y) {
      for (int x = v.x; x < v.x + v.width; ++x) {
        const bool differs = std::memcmp(a.pixel(x, y), b.pixel(x, y), 3) != 0;
        const int tx = x - v.x, ty = y - v.y;
        if (layout.text_area.Contains(tx, ty) || layout.chart_area.Contains(tx, ty)) continue;  // overlays change
        const bool on_moving = std::any_of(moving.begin(), moving.end(), [&](const PixelRect& r) { return r.Contains(x, y); });
        if (on_moving) {
          changed_on_body += differs;
        } else {
          ++checked_elsewhere;
          changed_elsewhere += differs;
        }
      }
    }
    // A point of the ground far to the right of the stage.
    const Eigen::Vector2d far = animation.ToPixel(tile, {layout.stage.foundation_length / 2 + 0.4, 0.8, layout.stage.ground_z()});
    ASSERT_TRUE(v.Contains(int(far.x()), int(far.y())));
    EXPECT_EQ(std::memcmp(a.pixel(int(far.x()), int(far.y())), b.pixel(int(far.x()), int(far.y())), 3), 0);
  }
  EXPECT_GT(changed_on_body, 500) << "the body and table moved between " << t1 << " and " << t2 << " s";
  EXPECT_GT(checked_elsewhere, 20000) << "too little of the frame lies outside the moving parts to judge";
  EXPECT_EQ(changed_elsewhere, 0) << "pixels away from the moving parts changed";
}

// One tile of `result` drawn at time t (640 x 360, 4x multisampling).
struct OneTile {
  OneTile(const Result& result, double t, double exaggeration = 1.0) {
    AnimationSettings settings;
    settings.width = 640;
    settings.height = 360;
    settings.exaggeration = exaggeration;
    settings.from = result.column("time").front();
    settings.to = result.column("time").back();
    animation = std::make_unique<Animation>(std::vector<const Result*>{&result}, settings);
    FrameRenderer renderer(TestContext(), settings.width, settings.height, 4);
    std::vector<TileDrawList> tiles;
    animation->Compose(t, &tiles);
    renderer.Draw(tiles);
    renderer.ReadBack(&image);
  }
  std::unique_ptr<Animation> animation;
  Image image;
};

Scenario LoadWith(const std::string& relative, const std::vector<Override>& overrides) {
  return LoadScenario(std::string(SLIDELAB_SOURCE_DIR "/") + relative, BuiltinScenarioSections(), overrides);
}

// Degrees of the line through pixels (x right, y down), measured counter-clockwise on screen.
double ScreenAngleDeg(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return std::atan2(-(b.y() - a.y()), b.x() - a.x()) * 180 / std::numbers::pi;
}

// A 20 degree slope: the table's back top edge, found in the pixels as the upper boundary of the
// stage against the ground (the clear colour), lies on the projection of the plane's line at 20
// degrees, built here from the angle (x downslope: (cos, 0, -sin)), not from the renderer's transform.
TEST(RenderScene, InclineIsDrawnAtItsAngle) {
  const double incline_deg = 20.0, theta = incline_deg * std::numbers::pi / 180;
  const Result result = EngineRegistry::Global().Get("coupled").Run(LoadWith(
      "scenarios/agreement/incline_downslope.yaml",
      {{"interface.incline_deg", "20"}, {"excitation.duration", "1"}, {"excitation.tail", "0"}, {"excitation.ramp", "0.4"}}));
  const double t = 0.5;
  const OneTile frame(result, t, 4.0);  // drawn sliding x4: a table long beside the body, more edge to see
  const Animation& animation = *frame.animation;
  const TileLayout& layout = animation.tile(0);
  const BodyPose pose = animation.Pose(0, t);
  const Scenario& scenario = *result.scenario;
  const auto on_incline = [&](double x, double y, double z) {  // plane frame -> world, at the test's angle
    return Eigen::Vector3d(x * std::cos(theta) + z * std::sin(theta), y, -x * std::sin(theta) + z * std::cos(theta));
  };
  const double half_table = layout.stage.table_length / 2, back = layout.stage.table_width / 2;
  const Eigen::Vector2d edge0 = animation.ToPixel(0, on_incline(pose.table_x - half_table, back, 0.0));
  const Eigen::Vector2d edge1 = animation.ToPixel(0, on_incline(pose.table_x + half_table, back, 0.0));
  // The body, which rises above the edge: its columns are left out.
  const double half_body = scenario.body.base.size[0] / 2;
  double body_x0 = 1e9, body_x1 = -1e9;
  for (int c = 0; c < 8; ++c) {
    const double x = animation.ToPixel(0, on_incline(pose.base_x + (c & 1 ? half_body : -half_body), c & 2 ? back : -back,
                                                     c & 4 ? scenario.body.base.size[2] : 0.0)).x();
    body_x0 = std::min(body_x0, x);
    body_x1 = std::max(body_x1, x);
  }
  const auto ground = Lighting::LitColor(Palette::kGround, {0.0f, 0.0f, 1.0f});
  std::vector<Eigen::Vector2d> boundary;
  const int inset = static_cast<int>(0.05 * (edge1.x() - edge0.x()));  // clear of the table's ends
  for (int x = int(edge0.x()) + inset; x < int(edge1.x()) - inset; ++x) {
    if (x > body_x0 - 4 && x < body_x1 + 4) continue;
    // From below the text panel (its first line may run past the panel's right side).
    for (int y = layout.text_area.y + layout.text_area.height + 1; y < layout.chart_area.y; ++y) {
      const std::uint8_t* rgb = frame.image.pixel(x, y);
      double differs = 0;
      for (int c = 0; c < 3; ++c) differs += std::abs(rgb[c] - 255.0 * ground[c]);
      // 40 levels summed over the channels: far above 8-bit rounding of the clear colour (<= 3),
      // about half the contrast with the table's lit top, so a half-covered edge pixel counts.
      if (differs > 40) {
        boundary.emplace_back(x, y);
        break;
      }
    }
  }
  ASSERT_GT(boundary.size(), 80u) << "too few columns of the edge to fit a line";
  // Least-squares line y = a + b x through the boundary pixels.
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (const auto& p : boundary) {
    sx += p.x(), sy += p.y(), sxx += p.x() * p.x(), sxy += p.x() * p.y();
  }
  const double count = double(boundary.size());
  const double b = (count * sxy - sx * sy) / (count * sxx - sx * sx), a = (sy - b * sx) / count;
  const double measured = ScreenAngleDeg({0, a}, {1, a + b});
  const double expected = ScreenAngleDeg(edge0, edge1);
  const double level = ScreenAngleDeg(animation.ToPixel(0, {pose.table_x - half_table, back, 0.0}),
                                      animation.ToPixel(0, {pose.table_x + half_table, back, 0.0}));
  ASSERT_GT(std::abs(expected - level), 10.0) << "the view must tell a 20 degree incline from a level table";
  // 0.5 degree: the edge is found to within about a pixel in each of > 80 columns spanning > 200
  // pixels, and the camera's perspective bends a straight edge by nothing (lines stay lines).
  EXPECT_NEAR(measured, expected, 0.5) << "level would be " << level << " degrees on screen";
  // And where it is: within 2 pixels of the projected edge at the middle column (anti-aliasing
  // moves an edge by at most a pixel; the found boundary is the first pixel that differs).
  const double x_mid = (boundary.front().x() + boundary.back().x()) / 2;
  const double y_expected = edge0.y() + (edge1.y() - edge0.y()) * (x_mid - edge0.x()) / (edge1.x() - edge0.x());
  EXPECT_NEAR(a + b * x_mid, y_expected, 2.0);
}

// A modal body (a slope's sliding mass, no base or plates) is drawn as a block whose sections shift
// by the first shear mode, sin(pi z / 2H), its top by plate1_disp: given channels that shift the top
// by a fifth of the block's length, the pixels show the sheared block where the mode puts it, and
// the ground where the unsheared block's top corner would be.
TEST(RenderScene, ModalBodyIsABlockShearedByItsMode) {
  const auto scenario = std::make_shared<const Scenario>(LoadWith("data/examples/slope.yaml", {{"interface.incline_deg", "0"}}));
  const double height = scenario->body.height;
  const double length = BodyLength(*scenario), width = BodyWidth(*scenario);
  ASSERT_GT(length, 0.0);
  const double top = 0.2 * length;  // m, the top's shift relative to the base
  Result result = MakeResult("synthetic", *scenario);
  result.scenario = scenario;
  const ChannelLayout channels(scenario->body.node_count());
  for (double time : {0.0, 1.0}) {
    std::vector<double> row(channels.count, 0.0);
    row[channels.time] = time;
    row[channels.sticking] = 1.0;
    row[channels.plate_disp(0)] = top;
    result.AppendRow(row.data());
  }
  const OneTile frame(result, 0.5);
  const Animation& animation = *frame.animation;
  const auto soil = Chromaticity(Palette::kSoil[0], Palette::kSoil[1], Palette::kSoil[2]);
  const auto seen_at = [&](const Eigen::Vector3d& world) {
    const Eigen::Vector2d pixel = animation.ToPixel(0, world);
    const std::uint8_t* rgb = frame.image.pixel(int(pixel.x()), int(pixel.y()));
    return ChromaticityDistance(Chromaticity(rgb[0] + 0.5, rgb[1] + 0.5, rgb[2] + 0.5), soil);
  };
  const auto shift = [&](double z) { return top * std::sin(std::numbers::pi * z / (2 * height)); };
  // 0.03 in chromaticity as for the plates; the table and ground are greys, > 0.1 away from soil.
  EXPECT_LT(seen_at({shift(height), 0.0, height}), 0.03) << "the centre of the top face";
  EXPECT_LT(seen_at({shift(height / 2), -width / 2, height / 2}), 0.03) << "the front face at mid-height";
  // The downslope (+x) edge of the front face at mid-height, where the mode puts it: soil just
  // inside it, not soil just outside (the camera, to the left, sees no +x face). A straight (linear)
  // shear would put the edge 0.21 x top = 0.84 m further upslope; 0.3 m either side keeps both
  // probes clear of the anti-aliased edge (~0.1 m a pixel here) and tells the two apart.
  const double edge = length / 2 + shift(height / 2);
  EXPECT_LT(seen_at({edge - 0.3, -width / 2, height / 2}), 0.03);
  EXPECT_GT(seen_at({edge + 0.3, -width / 2, height / 2}), 0.1);
  // The top's downslope front corner, shifted by the whole top displacement: soil just inside it
  // (beyond where an unsheared block would end), none just outside.
  EXPECT_LT(seen_at({length / 2 + top - 0.3, -width / 2, height - 0.3}), 0.03);
  EXPECT_GT(seen_at({length / 2 + top + 0.3, -width / 2, height - 0.3}), 0.1);
}

// A modal run through the coupled engine draws its sliding mass (it drew nothing before).
TEST(RenderScene, ModalRunDrawsTheSlidingMass) {
  const Result result = EngineRegistry::Global().Get("coupled").Run(
      LoadWith("data/examples/slope.yaml", {{"excitation.duration", "6"}, {"excitation.tail", "0"}}));
  const double t = 5.0;
  const OneTile frame(result, t);
  const Animation& animation = *frame.animation;
  const BodyPose pose = animation.Pose(0, t);
  const Scenario& scenario = *result.scenario;
  const double theta = scenario.incline_rad(), h = scenario.body.height / 2;
  const double x = pose.base_x + (pose.plate_x[0] - pose.base_x) * std::sin(std::numbers::pi / 4);
  // The front face's centre at mid-height, turned by the incline.
  const Eigen::Vector3d centre(x * std::cos(theta) + h * std::sin(theta), -BodyWidth(scenario) / 2,
                               -x * std::sin(theta) + h * std::cos(theta));
  const Eigen::Vector2d pixel = animation.ToPixel(0, centre);
  const std::uint8_t* rgb = frame.image.pixel(int(pixel.x()), int(pixel.y()));
  const auto soil = Chromaticity(Palette::kSoil[0], Palette::kSoil[1], Palette::kSoil[2]);
  EXPECT_LT(ChromaticityDistance(Chromaticity(rgb[0] + 0.5, rgb[1] + 0.5, rgb[2] + 0.5), soil), 0.03)
      << "pixel (" << pixel.x() << ", " << pixel.y() << ") is " << int(rgb[0]) << "," << int(rgb[1]) << "," << int(rgb[2]);
}

// The overlays are drawn single-sampled after the scene's multisampled pixels are resolved, and a
// line anti-aliases its own edge: across a straight line of width w at angle a, a column's summed
// coverage is w / cos(a) (the integral of its linear edge ramp), where an aliased line's would be a
// whole number of pixels.
TEST(RenderScene, OverlayLinesAreAntiAliasedWithoutMultisampling) {
  const int width = 200, height = 100;
  FrameRenderer renderer(TestContext(), width, height, 4);
  std::vector<TileDrawList> tiles(1);
  tiles[0].viewport = {0, 0, width, height};
  tiles[0].overlay.Fill({0, 0, width, height}, {1.0f, 1.0f, 1.0f, 1.0f});
  const double x0 = 10, y0 = 40, x1 = 190, y1 = 60, line_width = 1.6;
  tiles[0].overlay.Line(x0, y0, x1, y1, line_width, {0.0f, 0.0f, 0.0f, 1.0f});
  renderer.Draw(tiles);
  Image image;
  renderer.ReadBack(&image);
  const double expected = line_width / std::cos(std::atan2(y1 - y0, x1 - x0));
  int fractional_columns = 0;
  for (int x = 30; x <= 170; ++x) {
    double coverage = 0;
    for (int y = 0; y < height; ++y) coverage += (255.0 - image.pixel(x, y)[0]) / 255.0;
    // 0.15 pixel: sampling the linear ramp once a pixel misses its integral by at most about a
    // tenth of a pixel, 8-bit rounding over the ~4 pixels touched adds < 0.01.
    EXPECT_NEAR(coverage, expected, 0.15) << "column " << x;
    fractional_columns += std::abs(coverage - std::round(coverage)) > 0.2;
  }
  EXPECT_GT(fractional_columns, 50) << "partly covered pixels: the edge is anti-aliased";
}

}  // namespace
}  // namespace slidelab::render
