#include "render/animation.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/base/error.h"
#include "render/bitmap_font.h"
#include "render/text_fit.h"

namespace slidelab::render {

namespace {

constexpr std::size_t kPanelCharacters = 30;  // the text panel's fixed width, in characters
constexpr int kPanelLines = 4;

// The axis half-span of the sliding chart (mm): the largest |sliding| rounded up to 1, 2, 2.5 or 5 x 10^k.
double ChartRange(double max_abs_mm) {
  if (max_abs_mm <= 0) return 1.0;
  const double decade = std::pow(10.0, std::floor(std::log10(max_abs_mm)));
  for (double step : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    if (step * decade >= max_abs_mm) return step * decade;
  }
  return 10 * decade;
}

std::vector<double> ScaledColumn(const Result& result, const std::string& name, double factor) {
  std::vector<double> values = result.column(name);
  for (double& v : values) v *= factor;
  return values;
}

std::vector<AnimationTile> TilesOf(const std::vector<const Result*>& results) {
  std::vector<AnimationTile> tiles;
  for (const Result* result : results) tiles.push_back({result, "", "", ""});
  return tiles;
}

}  // namespace

Animation::Animation(const std::vector<const Result*>& results, const AnimationSettings& settings)
    : Animation(TilesOf(results), settings) {}

Animation::Animation(const std::vector<AnimationTile>& sources, const AnimationSettings& settings)
    : settings_(settings) {
  std::vector<const Result*> results;
  for (const AnimationTile& source : sources) {
    run_index_.push_back(source.result ? static_cast<int>(results.size()) : -1);
    if (source.result) results.push_back(source.result);
  }
  if (results.empty()) throw InputError("nothing to render: no results");
  if (!(settings.exaggeration > 0) || !std::isfinite(settings.exaggeration)) {
    throw InputError("--exaggerate must be a positive number (got " + fmt::format("{}", settings.exaggeration) + ")");
  }
  for (const Result* result : results) samplers_.emplace_back(*result, settings.exaggeration);
  double start = -INFINITY, end = INFINITY;
  for (const auto& sampler : samplers_) {
    start = std::max(start, sampler.start_time());
    end = std::min(end, sampler.end_time());
  }
  if (!(settings.from >= start - 1e-9 && settings.to <= end + 1e-9 && settings.from < settings.to)) {
    throw InputError(fmt::format("--from {} --to {}: the window must satisfy {} <= from < to <= {} (the time every "
                                 "result covers)", settings.from, settings.to, start, end));
  }

  // One grid of equal tiles: a row for up to three, else as square as it goes.
  const int tile_count = static_cast<int>(sources.size());
  const int n = static_cast<int>(results.size());
  const int columns = tile_count <= 3 ? tile_count : static_cast<int>(std::ceil(std::sqrt(double(tile_count))));
  const int rows = (tile_count + columns - 1) / columns;
  const int tile_width = settings.width / columns, tile_height = settings.height / rows;
  text_scale_ = std::max(1, std::min(tile_height / 300, tile_width / 260));

  // Stage and framing shared by all tiles, so that they compare at one scale.
  double max_sliding = 0, max_table = 0, max_sliding_mm = 0;
  Stage stage;
  std::vector<WorldBox> reaches;  // each body's reach over the whole run, in its plane's frame
  for (const Result* result : results) {
    for (double s : result->column("sliding_disp")) max_sliding_mm = std::max(max_sliding_mm, 1000 * std::abs(s));
  }
  for (int i = 0; i < n; ++i) {
    const Result& result = *results[i];
    const auto& time = result.column("time");
    double result_sliding = 0;
    const auto& sliding = result.column("sliding_disp");
    const auto& table = result.column("table_disp");
    for (std::size_t r = 0; r < time.size(); ++r) {
      result_sliding = std::max(result_sliding, settings.exaggeration * std::abs(sliding[r]));
      max_table = std::max(max_table, std::abs(table[r]));
    }
    max_sliding = std::max(max_sliding, result_sliding);
    const Stage own = LayOutStage(*result.scenario, max_sliding, max_table);
    stage.table_length = std::max(stage.table_length, own.table_length);
    stage.table_width = std::max(stage.table_width, own.table_width);
    stage.foundation_length = std::max(stage.foundation_length, own.foundation_length);
    stage.table_thickness = std::max(stage.table_thickness, own.table_thickness);
    stage.foundation_height = std::max(stage.foundation_height, own.foundation_height);
    // The body's reach over the whole run, plates (or a modal body's top) included.
    const Scenario& scenario = *result.scenario;
    const double half_length = BodyLength(scenario) / 2;
    WorldBox reach{Eigen::Vector3d(INFINITY, 0, 0), Eigen::Vector3d(-INFINITY, 0, BodyTopZ(scenario))};
    for (std::size_t r = 0; r < time.size(); r += 5) {
      const BodyPose pose = samplers_[i].At(time[r]);
      reach.lo.x() = std::min(reach.lo.x(), pose.base_x - half_length);
      reach.hi.x() = std::max(reach.hi.x(), pose.base_x + half_length);
      for (std::size_t p = 0; p < pose.plate_x.size(); ++p) {
        const double half = scenario.body.kind == BodyKind::kModal ? half_length : scenario.body.plates[p].radius;
        reach.lo.x() = std::min(reach.lo.x(), pose.plate_x[p] - half);
        reach.hi.x() = std::max(reach.hi.x(), pose.plate_x[p] + half);
      }
    }
    reaches.push_back(reach);
  }
  // Everything over the whole run in world coordinates: each tile's stage and body, turned by its
  // incline.
  WorldBox box{Eigen::Vector3d(INFINITY, INFINITY, INFINITY), Eigen::Vector3d(-INFINITY, -INFINITY, -INFINITY)};
  for (int i = 0; i < n; ++i) {
    Stage own = stage;
    own.incline_rad = results[i]->scenario->incline_rad();
    WorldBox reach = reaches[i];
    reach.lo.x() = std::min(reach.lo.x(), -stage.foundation_length / 2);
    reach.hi.x() = std::max(reach.hi.x(), stage.foundation_length / 2);
    reach.lo.y() = -stage.table_width / 2 - 0.05;
    reach.hi.y() = stage.table_width / 2 + 0.05;
    reach.lo.z() = -stage.table_thickness;
    for (int c = 0; c < 8; ++c) {
      const Eigen::Vector3d corner(c & 1 ? reach.hi.x() : reach.lo.x(), c & 2 ? reach.hi.y() : reach.lo.y(),
                                   c & 4 ? reach.hi.z() : reach.lo.z());
      const Eigen::Vector3d world = own.ToWorld(corner);
      box.lo = box.lo.cwiseMin(world);
      box.hi = box.hi.cwiseMax(world);
    }
    box.lo.z() = std::min(box.lo.z(), own.ground_z());
  }

  const int line_height = (Overlay::TextHeight(text_scale_) * 4) / 3 + 2;
  const int margin = 8;
  const double range = ChartRange(max_sliding_mm);
  for (const Result* result : results) {
    charts_.emplace_back(result->column("time"), ScaledColumn(*result, "sliding_disp", 1000.0), settings.from,
                         settings.to, range, "sliding_disp (mm)");
  }
  for (int i = 0; i < tile_count; ++i) {
    const AnimationTile& source = sources[i];
    TileLayout tile;
    tile.result = source.result;
    tile.engine = source.result ? source.result->engine : source.engine;
    tile.scenario = source.result ? source.result->scenario->name : source.scenario;
    tile.failure = source.result ? "" : source.failure;
    tile.viewport = {(i % columns) * tile_width, (i / columns) * tile_height, tile_width, tile_height};
    tile.text_area = {margin, margin, Overlay::TextWidth(std::string(kPanelCharacters, 'x'), text_scale_) + 2 * margin,
                      kPanelLines * line_height + margin};
    const int chart_height = std::max(64, tile_height / 5);
    tile.chart_area = {margin, tile_height - chart_height - margin, tile_width - 2 * margin, chart_height};
    // The scene fills the tile between the text panel and the chart.
    const double chart_top_ndc = 1.0 - 2.0 * (tile.chart_area.y - margin) / tile_height;
    const double text_bottom_ndc = 1.0 - 2.0 * (tile.text_area.y + tile.text_area.height + margin) / tile_height;
    tile.camera = FitCamera(box, double(tile_width) / tile_height, {-0.94, chart_top_ndc, 0.94, text_bottom_ndc});
    tile.stage = stage;
    if (source.result) tile.stage.incline_rad = source.result->scenario->incline_rad();
    // Rods drawn at least about 1.5 pixels across, whatever their scale.
    const double metres_per_pixel = (box.hi.z() - box.lo.z()) / ((text_bottom_ndc - chart_top_ndc) / 2 * tile_height);
    tile.stage.min_rod_radius = 0.75 * metres_per_pixel;
    tiles_.push_back(tile);
  }
}

Eigen::Vector2d Animation::ToPixel(int tile, const Eigen::Vector3d& world) const {
  const TileLayout& layout = tiles_[tile];
  const Eigen::Vector3d ndc = layout.camera.ToNdc(world);
  return {layout.viewport.x + (ndc.x() + 1) / 2 * layout.viewport.width,
          layout.viewport.y + (1 - ndc.y()) / 2 * layout.viewport.height};
}

void Animation::DrawText(const TileLayout& tile, const BodyPose& pose, Overlay* overlay) const {
  const Result& result = *tile.result;
  const int s = text_scale_;
  const int line_height = (Overlay::TextHeight(s) * 4) / 3 + 2;
  const PixelRect& panel = tile.text_area;
  overlay->Fill(panel, {1.0f, 1.0f, 1.0f, 0.78f});
  const Rgba ink{0.10f, 0.10f, 0.12f, 1.0f};
  int x = panel.x + 8, y = panel.y + 6;
  overlay->Text(x, y, NameLine(tile), s, ink);
  y += line_height;
  overlay->Text(x, y, fmt::format("t = {:7.3f} s", pose.time), s, ink);
  y += line_height;
  const std::string sliding = fmt::format("sliding = {:+6.1f} mm  ", 1000 * pose.sliding_disp);
  overlay->Text(x, y, sliding, s, ink);
  const bool fixed = result.scenario->interface.condition == InterfaceCondition::kFixed;
  const std::string state = fixed ? "FIXED" : (pose.sticking ? "STICK" : "SLIP");
  const Rgba state_color = fixed ? Rgba{0.35f, 0.35f, 0.38f, 1.0f}
                                 : (pose.sticking ? Rgba{0.10f, 0.55f, 0.20f, 1.0f} : Rgba{0.85f, 0.12f, 0.10f, 1.0f});
  const int state_x = x + Overlay::TextWidth(sliding, s);
  overlay->Fill({state_x - 3, y - 3, Overlay::TextWidth(state, s) + 6, Overlay::TextHeight(s) + 4}, state_color);
  overlay->Text(state_x, y, state, s, {1.0f, 1.0f, 1.0f, 1.0f});
  y += line_height;
  const double x_factor = settings_.exaggeration;
  const std::string scale = x_factor == 1.0 ? "drawn to scale"
                                            : Ellipsize(fmt::format("sliding, deformation x{:g}", x_factor), kPanelCharacters);
  overlay->Text(x, y, scale, s, x_factor == 1.0 ? ink : Rgba{0.75f, 0.10f, 0.55f, 1.0f});
}

void Animation::DrawFailure(const TileLayout& tile, Overlay* overlay) const {
  const int s = text_scale_;
  const int line_height = (Overlay::TextHeight(s) * 4) / 3 + 2;
  const PixelRect& panel = tile.text_area;
  overlay->Fill(panel, {1.0f, 1.0f, 1.0f, 0.78f});
  const Rgba ink{0.10f, 0.10f, 0.12f, 1.0f}, red{0.85f, 0.12f, 0.10f, 1.0f};
  const int x = panel.x + 8;
  overlay->Text(x, panel.y + 6, NameLine(tile), s, ink);
  const std::string banner = "RUN FAILED";
  const int banner_y = panel.y + 6 + line_height;
  overlay->Fill({x - 3, banner_y - 3, Overlay::TextWidth(banner, s) + 6, Overlay::TextHeight(s) + 4}, red);
  overlay->Text(x, banner_y, banner, s, {1.0f, 1.0f, 1.0f, 1.0f});
  // The reason, wrapped across the tile under the panel, in as many lines as fit above the chart.
  const int width = tile.viewport.width - 2 * panel.x;
  const int top = panel.y + panel.height + 8, bottom = tile.chart_area.y - 8;
  const std::size_t columns = std::max(1, (width - 16) / (FontAtlas::kCellWidth * s));
  const std::size_t rows = std::max(1, (bottom - top - 12) / line_height);
  const std::vector<std::string> lines = WrapText(tile.failure, columns, rows);
  overlay->Fill({panel.x, top, width, static_cast<int>(lines.size()) * line_height + 12}, {1.0f, 1.0f, 1.0f, 0.78f});
  for (std::size_t i = 0; i < lines.size(); ++i) overlay->Text(x, top + 6 + static_cast<int>(i) * line_height, lines[i], s, red);
}

// "engine  scenario", the scenario's name shortened in its middle when the line is wider than the panel.
std::string Animation::NameLine(const TileLayout& tile) {
  const std::size_t room = kPanelCharacters > tile.engine.size() + 2 ? kPanelCharacters - tile.engine.size() - 2 : 0;
  if (room < 8) return Ellipsize(tile.engine + "  " + tile.scenario, kPanelCharacters);
  return tile.engine + "  " + Ellipsize(tile.scenario, room);
}

void Animation::Compose(double t, std::vector<TileDrawList>* draw_lists) const {
  draw_lists->resize(tiles_.size());
  for (std::size_t i = 0; i < tiles_.size(); ++i) {
    const TileLayout& tile = tiles_[i];
    TileDrawList& list = (*draw_lists)[i];
    list.viewport = tile.viewport;
    list.camera = tile.camera;
    list.scene.clear();
    list.overlay.Clear();
    if (tile.result) {
      const BodyPose pose = samplers_[run_index_[i]].At(t);
      AppendScene(*tile.result->scenario, tile.stage, pose, &list.scene);
      DrawText(tile, pose, &list.overlay);
      charts_[run_index_[i]].Draw(tile.chart_area, t, &list.overlay);
    } else {
      DrawFailure(tile, &list.overlay);
    }
    // Thin lines between neighbouring tiles.
    const Rgba line{0.35f, 0.35f, 0.38f, 1.0f};
    if (tile.viewport.x + 2 * tile.viewport.width <= settings_.width) {
      list.overlay.Fill({tile.viewport.width - 2, 0, 2, tile.viewport.height}, line);
    }
    if (tile.viewport.y + 2 * tile.viewport.height <= settings_.height) {
      list.overlay.Fill({0, tile.viewport.height - 2, tile.viewport.width, 2}, line);
    }
  }
}

}  // namespace slidelab::render
