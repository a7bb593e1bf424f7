#include "render/scene_mesh.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "render/rod_curve.h"

namespace slidelab::render {

namespace {

using Vec3 = Eigen::Vector3d;
using Color = std::array<float, 3>;

constexpr int kDiscSides = 32;
constexpr int kRodSides = 12;
constexpr int kRodRings = 24;

void Push(std::vector<Vertex>* out, const Vec3& p, const Vec3& n, const Color& c) {
  out->push_back({{static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())},
                  {static_cast<float>(n.x()), static_cast<float>(n.y()), static_cast<float>(n.z())},
                  {c[0], c[1], c[2]}});
}

void Quad(std::vector<Vertex>* out, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, const Vec3& n,
          const Color& color) {
  Push(out, a, n, color);
  Push(out, b, n, color);
  Push(out, c, n, color);
  Push(out, a, n, color);
  Push(out, c, n, color);
  Push(out, d, n, color);
}

// A quad lit by the normal of its plane (a, b, d counter-clockwise seen from outside).
void FlatQuad(std::vector<Vertex>* out, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, const Color& color) {
  Quad(out, a, b, c, d, (b - a).cross(d - a).normalized(), color);
}

// Faces of a hexahedron, to draw all or some of them.
enum Face : unsigned { kTop = 1, kBottom = 2, kFront = 4, kBack = 8, kLow = 16, kHigh = 32, kAllFaces = 63 };

// A hexahedron from its corners P(i, j, k) (i: low/high x, j: front/back y, k: bottom/top z): a box,
// a sheared slab or a wedge.
template <typename Corner>
void Hexahedron(std::vector<Vertex>* out, const Corner& P, const Color& color, unsigned faces = kAllFaces) {
  if (faces & kTop) FlatQuad(out, P(0, 0, 1), P(1, 0, 1), P(1, 1, 1), P(0, 1, 1), color);
  if (faces & kBottom) FlatQuad(out, P(0, 1, 0), P(1, 1, 0), P(1, 0, 0), P(0, 0, 0), color);
  if (faces & kFront) FlatQuad(out, P(0, 0, 0), P(1, 0, 0), P(1, 0, 1), P(0, 0, 1), color);  // -y
  if (faces & kBack) FlatQuad(out, P(1, 1, 0), P(0, 1, 0), P(0, 1, 1), P(1, 1, 1), color);   // +y
  if (faces & kLow) FlatQuad(out, P(0, 1, 0), P(0, 0, 0), P(0, 0, 1), P(0, 1, 1), color);    // -x
  if (faces & kHigh) FlatQuad(out, P(1, 0, 0), P(1, 1, 0), P(1, 1, 1), P(1, 0, 1), color);   // +x
}

// An axis-aligned box from its low and high corners.
void Box(std::vector<Vertex>* out, const Vec3& lo, const Vec3& hi, const Color& color) {
  Hexahedron(out, [&](int i, int j, int k) { return Vec3(i ? hi.x() : lo.x(), j ? hi.y() : lo.y(), k ? hi.z() : lo.z()); },
             color);
}

// A modal body: a block of the drawn length and width, `height` high, centred at x = base_x at its
// bottom, each section shifted along x by the mode shape for a top shift `top`; a stack of slabs,
// only its outer faces drawn.
void ShearBlock(std::vector<Vertex>* out, const Scenario& scenario, double base_x, double top, const Color& color) {
  constexpr int kSlabs = 16;
  const double length = BodyLength(scenario), width = BodyWidth(scenario), height = BodyTopZ(scenario);
  for (int slab = 0; slab < kSlabs; ++slab) {
    const double z[2] = {height * slab / kSlabs, height * (slab + 1) / kSlabs};
    const auto P = [&](int i, int j, int k) {
      return Vec3(base_x + ModalShift(scenario, z[k], top) + (i ? length / 2 : -length / 2), j ? width / 2 : -width / 2, z[k]);
    };
    const unsigned caps = (slab == 0 ? kBottom : 0u) | (slab == kSlabs - 1 ? kTop : 0u);
    Hexahedron(out, P, color, kFront | kBack | kLow | kHigh | caps);
  }
}

// A disc (short vertical cylinder) centred at `centre`.
void Disc(std::vector<Vertex>* out, const Vec3& centre, double radius, double thickness, const Color& color) {
  const Vec3 up(0, 0, thickness / 2);
  for (int s = 0; s < kDiscSides; ++s) {
    const double a0 = 2 * std::numbers::pi * s / kDiscSides, a1 = 2 * std::numbers::pi * (s + 1) / kDiscSides;
    const Vec3 r0(std::cos(a0), std::sin(a0), 0), r1(std::cos(a1), std::sin(a1), 0);
    const Vec3 p0 = centre + radius * r0, p1 = centre + radius * r1;
    Push(out, centre + up, Vec3(0, 0, 1), color);
    Push(out, p0 + up, Vec3(0, 0, 1), color);
    Push(out, p1 + up, Vec3(0, 0, 1), color);
    Push(out, centre - up, Vec3(0, 0, -1), color);
    Push(out, p1 - up, Vec3(0, 0, -1), color);
    Push(out, p0 - up, Vec3(0, 0, -1), color);
    // The rim, smooth-shaded.
    Push(out, p0 - up, r0, color);
    Push(out, p1 - up, r1, color);
    Push(out, p1 + up, r1, color);
    Push(out, p0 - up, r0, color);
    Push(out, p1 + up, r1, color);
    Push(out, p0 + up, r0, color);
  }
}

// A round tube of `radius` along the rod's curve x(z), at lateral position y, from z0 (the clamp).
void Tube(std::vector<Vertex>* out, const RodCurve& curve, double base_x, double y, double z0, double radius,
          const Color& color) {
  std::vector<Vec3> centres, tangents;
  for (int r = 0; r <= kRodRings; ++r) {
    const double z = curve.top() * r / kRodRings;
    centres.emplace_back(base_x + curve.x(z), y, z0 + z);
    tangents.push_back(Vec3(curve.slope(z), 0, 1).normalized());
  }
  const auto ring_point = [&](int r, int s, Vec3* normal) {
    const double a = 2 * std::numbers::pi * s / kRodSides;
    const Vec3 side(0, 1, 0);
    const Vec3 across = side.cross(tangents[r]).normalized();  // in the x-z plane, normal to the rod
    *normal = std::cos(a) * across + std::sin(a) * side;
    return Vec3(centres[r] + radius * *normal);
  };
  for (int r = 0; r < kRodRings; ++r) {
    for (int s = 0; s < kRodSides; ++s) {
      Vec3 n00, n01, n10, n11;
      const Vec3 p00 = ring_point(r, s, &n00), p01 = ring_point(r, s + 1, &n01);
      const Vec3 p10 = ring_point(r + 1, s, &n10), p11 = ring_point(r + 1, s + 1, &n11);
      Push(out, p00, n00, color);
      Push(out, p01, n01, color);
      Push(out, p11, n11, color);
      Push(out, p00, n00, color);
      Push(out, p11, n11, color);
      Push(out, p10, n10, color);
    }
  }
}

int PlateCount(const Scenario& scenario) {
  return scenario.body.kind == BodyKind::kLumped ? static_cast<int>(scenario.body.plates.size()) : 0;
}

}  // namespace

double BaseTopZ(const Scenario& scenario) { return scenario.body.base.size[2]; }

double BodyLength(const Scenario& scenario) {
  return scenario.body.kind == BodyKind::kModal ? kModalLengthOverHeight * scenario.body.height : scenario.body.base.size[0];
}

double BodyWidth(const Scenario& scenario) {
  return scenario.body.kind == BodyKind::kModal ? scenario.body.height : scenario.body.base.size[1];
}

double BodyTopZ(const Scenario& scenario) {
  if (scenario.body.kind == BodyKind::kModal) return scenario.body.height;
  double top = BaseTopZ(scenario);
  for (int i = 0; i < PlateCount(scenario); ++i) {
    top = std::max(top, PlateCentreZ(scenario, i) + scenario.body.plates[i].thickness / 2);
  }
  return top;
}

double ModalShift(const Scenario& scenario, double z, double top) {
  return top * std::sin(std::numbers::pi * z / (2 * scenario.body.height));
}

double Stage::ground_z() const {
  // The foundation's top runs under the table's bottom; its downslope end is its lowest point.
  return -foundation_length / 2 * std::sin(incline_rad) - table_thickness * std::cos(incline_rad) - foundation_height;
}

Eigen::Vector3d Stage::ToWorld(const Eigen::Vector3d& p) const {
  // Turned about y so that +x (downslope) points down to the right: x' = (cos, 0, -sin).
  const double c = std::cos(incline_rad), s = std::sin(incline_rad);
  return {c * p.x() + s * p.z(), p.y(), -s * p.x() + c * p.z()};
}

double PlateCentreZ(const Scenario& scenario, int plate) {
  return BaseTopZ(scenario) + scenario.body.plates[plate].height;
}

Stage LayOutStage(const Scenario& scenario, double max_sliding, double max_table) {
  const double length = BodyLength(scenario);
  double max_radius = 0.0;
  for (const auto& plate : scenario.body.plates) max_radius = std::max(max_radius, plate.radius);
  Stage stage;
  // The table is long enough for the body to slide on and keeps a margin on either side.
  stage.table_length = std::max(1.6 * length, length + 2 * max_sliding + 0.3);
  stage.table_width = std::max(BodyWidth(scenario), 2 * max_radius) + 0.3;
  stage.foundation_length = stage.table_length + 2 * max_table;
  if (scenario.body.kind == BodyKind::kModal) {
    // A sliding mass metres high: the ground under it drawn in proportion, not as a lab table.
    stage.table_thickness = std::max(stage.table_thickness, 0.04 * scenario.body.height);
    stage.foundation_height = std::max(stage.foundation_height, 0.08 * scenario.body.height);
  }
  stage.incline_rad = scenario.incline_rad();
  return stage;
}

void AppendScene(const Scenario& scenario, const Stage& stage, const BodyPose& pose, std::vector<Vertex>* out) {
  // Nearest first (plates, rods, base, table, foundation, ground): the depth test then rejects what
  // is hidden before it is shaded, which is most of the cost on a software rasterizer.
  const auto& size = scenario.body.base.size;
  const int plates = PlateCount(scenario);
  const std::size_t first = out->size();  // from here on, built in the plane's frame
  if (scenario.body.kind == BodyKind::kModal) {
    ShearBlock(out, scenario, pose.base_x, pose.plate_x.at(0) - pose.base_x, Palette::kSoil);
  }
  if (plates > 0) {
    for (int i = plates - 1; i >= 0; --i) {
      const Plate& plate = scenario.body.plates[i];
      Disc(out, Vec3(pose.plate_x[i], 0, PlateCentreZ(scenario, i)), plate.radius, plate.thickness, Palette::kPlate);
    }
    const Rods& rods = scenario.body.rods;
    std::vector<double> heights, deflections;
    for (int i = 0; i < plates; ++i) {
      heights.push_back(scenario.body.plates[i].height);
      deflections.push_back(pose.plate_x[i] - pose.base_x);
    }
    const RodCurve curve(heights, deflections);
    const int rod_count = rods.count > 0 ? rods.count : 1;  // a shear-model body still shows its axis
    const double spacing = rods.count > 1 ? rods.spacing : 0.0;
    const double radius = std::max(rods.diameter > 0 ? rods.diameter / 2 : 0.01, stage.min_rod_radius);
    for (int r = 0; r < rod_count; ++r) {
      const double y = rod_count > 1 ? -spacing / 2 + spacing * r / (rod_count - 1) : 0.0;
      Tube(out, curve, pose.base_x, y, BaseTopZ(scenario), radius, Palette::kRod);
    }
  }
  if (scenario.body.kind != BodyKind::kModal) {
    Box(out, Vec3(pose.base_x - size[0] / 2, -size[1] / 2, 0.0), Vec3(pose.base_x + size[0] / 2, size[1] / 2, size[2]),
        Palette::kBase);
  }
  const double tw = stage.table_width / 2;
  Box(out, Vec3(pose.table_x - stage.table_length / 2, -tw, -stage.table_thickness),
      Vec3(pose.table_x + stage.table_length / 2, tw, 0.0), Palette::kTable);
  if (stage.incline_rad != 0.0) {
    for (std::size_t v = first; v < out->size(); ++v) {
      Vertex& vertex = (*out)[v];
      const Vec3 p = stage.ToWorld(Vec3(vertex.position[0], vertex.position[1], vertex.position[2]));
      const Vec3 n = stage.ToWorld(Vec3(vertex.normal[0], vertex.normal[1], vertex.normal[2]));
      for (int a = 0; a < 3; ++a) {
        vertex.position[a] = static_cast<float>(p[a]);
        vertex.normal[a] = static_cast<float>(n[a]);
      }
    }
  }
  // The foundation: its top under the table along the plane, its bottom on the level ground (a
  // box when level, a wedge on an incline).
  const double ground_z = stage.ground_z();
  const double fw = stage.table_width / 2 + 0.05;
  Hexahedron(out, [&](int i, int j, int k) {
    const Vec3 top = stage.ToWorld(Vec3(i ? stage.foundation_length / 2 : -stage.foundation_length / 2, 0.0,
                                        -stage.table_thickness));
    return Vec3(top.x(), j ? fw : -fw, k ? top.z() : ground_z);
  }, Palette::kFoundation);
  // The ground is not drawn: FrameRenderer clears to its lit colour (a level plane under one
  // directional light has one colour).
}

}  // namespace slidelab::render
