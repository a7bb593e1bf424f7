#pragma once
// What every frame of an animation shows: one tile per Result, side by side on one time base, each
// with the scene at time t, a fixed camera that frames the whole run, the text panel (engine, time,
// sliding, stick or slip, exaggeration) and the strip chart of sliding_disp with its cursor. A run
// that failed keeps its tile, which then shows why instead of a scene.

#include <string>
#include <vector>

#include "core/model/result.h"
#include "render/body_pose.h"
#include "render/camera.h"
#include "render/frame_renderer.h"
#include "render/scene_mesh.h"
#include "render/strip_chart.h"

namespace slidelab::render {

struct AnimationSettings {
  int width = 1280;            // pixels, the whole frame
  int height = 720;
  double exaggeration = 1.0;   // drawn sliding and deformation over the computed ones
  double from = 0.0;           // s, the window shown (the chart's time axis)
  double to = 0.0;
};

// One tile's source: a run's Result, or a run that failed (no Result) and the reason.
struct AnimationTile {
  const Result* result = nullptr;
  std::string engine, scenario;  // of a failed run (a Result names its own)
  std::string failure;           // the reason, drawn on the tile
};

struct TileLayout {
  const Result* result = nullptr;  // null for a failed run
  std::string engine, scenario;
  std::string failure;             // why the run failed (empty for a Result)
  PixelRect viewport;    // in the frame
  PixelRect text_area;   // in the tile: the text panel (it changes from frame to frame)
  PixelRect chart_area;  // in the tile: the strip chart (its cursor moves)
  Camera camera;
  Stage stage;
};

class Animation {
 public:
  // The results must outlive the animation. Throws InputError for an exaggeration that is not
  // positive and finite, or a window [from, to] outside the time every result covers, or no Result
  // among the tiles.
  Animation(const std::vector<AnimationTile>& tiles, const AnimationSettings& settings);
  Animation(const std::vector<const Result*>& results, const AnimationSettings& settings);
  const AnimationSettings& settings() const { return settings_; }
  int tile_count() const { return static_cast<int>(tiles_.size()); }
  const TileLayout& tile(int i) const { return tiles_[i]; }
  // The pose of a tile with a Result.
  BodyPose Pose(int tile, double t) const { return samplers_[run_index_[tile]].At(t); }
  // Pixel position in the frame (x right, y down) of a world point seen in tile `tile`.
  Eigen::Vector2d ToPixel(int tile, const Eigen::Vector3d& world) const;

  // Fills one draw list per tile for time t (s).
  void Compose(double t, std::vector<TileDrawList>* tiles) const;

 private:
  void DrawText(const TileLayout& tile, const BodyPose& pose, Overlay* overlay) const;
  void DrawFailure(const TileLayout& tile, Overlay* overlay) const;
  static std::string NameLine(const TileLayout& tile);
  AnimationSettings settings_;
  std::vector<PoseSampler> samplers_;  // one per Result
  std::vector<StripChart> charts_;     // one per Result
  std::vector<int> run_index_;         // a tile's Result's index in samplers_ and charts_, -1 if failed
  std::vector<TileLayout> tiles_;
  int text_scale_ = 2;
};

}  // namespace slidelab::render
