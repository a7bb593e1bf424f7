#pragma once
// The triangles of one tile's scene at one instant, in world coordinates (x along the motion, y
// across it, z up; the table's top at z = 0): the fixed foundation (on a level ground that is the
// frame's clear colour), the table, the base box,
// the rods as tubes along their deflected curves (RodCurve), the plates as discs. About 2,000
// triangles for the reference body (32-sided discs, rods 12 sides by 24 rings). A modal body (a
// slope's sliding mass) is a block whose sections shift by its mode shape. On an incline the table
// and body are built in the plane's frame (x downslope) and turned by the angle about y, so the
// plane descends to the right and gravity stays straight down; the foundation becomes a wedge
// standing on the level ground.

#include <Eigen/Dense>

#include <array>
#include <vector>

#include "core/model/scenario.h"
#include "render/body_pose.h"

namespace slidelab::render {

struct Vertex {
  float position[3];
  float normal[3];
  float color[3];
};

// Linear RGB colours of the scene's parts (the tests look for them).
struct Palette {
  static constexpr std::array<float, 3> kGround{0.80f, 0.80f, 0.74f};  // the clear colour, lit
  static constexpr std::array<float, 3> kFoundation{0.42f, 0.44f, 0.47f};
  static constexpr std::array<float, 3> kTable{0.64f, 0.67f, 0.72f};
  static constexpr std::array<float, 3> kBase{0.18f, 0.40f, 0.76f};
  static constexpr std::array<float, 3> kRod{0.30f, 0.30f, 0.32f};
  static constexpr std::array<float, 3> kPlate{0.95f, 0.60f, 0.08f};
  static constexpr std::array<float, 3> kSoil{0.62f, 0.46f, 0.30f};  // a modal body's sliding mass
};

// Sizes fixed for a whole animation so nothing but the motion changes between frames.
struct Stage {
  double table_length = 0.0;       // m, along x
  double table_width = 0.0;        // m, along y
  double table_thickness = 0.06;   // m, below z = 0
  double foundation_length = 0.0;  // m, the fixed block the table rides on
  double foundation_height = 0.10; // m, below the table (at its lowest end on an incline)
  double incline_rad = 0.0;        // the plane's angle, x downslope (Scenario::incline_rad)
  double min_rod_radius = 0.0;     // m, rods are drawn at least this thick (0: to scale)
  // The level ground's height (world z, m): under the foundation's lowest end.
  double ground_z() const;
  // World coordinates of a point given in the plane's frame (x downslope, z normal to the plane).
  Eigen::Vector3d ToWorld(const Eigen::Vector3d& on_plane) const;
};

// The stage for a body whose drawn sliding reaches `max_sliding` (m, exaggerated) and whose table
// travels up to `max_table` (m) either way.
Stage LayOutStage(const Scenario& scenario, double max_sliding, double max_table);

// Appends the scene's triangles (3 vertices each) for `pose`.
void AppendScene(const Scenario& scenario, const Stage& stage, const BodyPose& pose, std::vector<Vertex>* out);

// Heights above the table top (z, m) of plate i's centre and of the base top.
double BaseTopZ(const Scenario& scenario);
double PlateCentreZ(const Scenario& scenario, int plate);

// The body's drawn extent in the plane's frame (m): along x, across (y), and its top above the
// table. A modal body has no plan size in the model: it is drawn ModalLengthOverHeight times as long
// as it is high and as wide as it is high.
inline constexpr double kModalLengthOverHeight = 2.0;
double BodyLength(const Scenario& scenario);
double BodyWidth(const Scenario& scenario);
double BodyTopZ(const Scenario& scenario);

// The shift along x (m) of a modal body's section at height z above its base when its top is
// shifted by `top`: the uniform shear beam's first mode, sin(pi z / 2H).
double ModalShift(const Scenario& scenario, double z, double top);

}  // namespace slidelab::render
