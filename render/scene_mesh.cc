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

// An axis-aligned box from its low and high corners.
void Box(std::vector<Vertex>* out, const Vec3& lo, const Vec3& hi, const Color& color) {
  const auto P = [&](int i, int j, int k) { return Vec3(i ? hi.x() : lo.x(), j ? hi.y() : lo.y(), k ? hi.z() : lo.z()); };
  Quad(out, P(0, 0, 1), P(1, 0, 1), P(1, 1, 1), P(0, 1, 1), Vec3(0, 0, 1), color);   // top
  Quad(out, P(0, 1, 0), P(1, 1, 0), P(1, 0, 0), P(0, 0, 0), Vec3(0, 0, -1), color);  // bottom
  Quad(out, P(0, 0, 0), P(1, 0, 0), P(1, 0, 1), P(0, 0, 1), Vec3(0, -1, 0), color);  // front (-y)
  Quad(out, P(1, 1, 0), P(0, 1, 0), P(0, 1, 1), P(1, 1, 1), Vec3(0, 1, 0), color);   // back
  Quad(out, P(0, 1, 0), P(0, 0, 0), P(0, 0, 1), P(0, 1, 1), Vec3(-1, 0, 0), color);  // -x
  Quad(out, P(1, 0, 0), P(1, 1, 0), P(1, 1, 1), P(1, 0, 1), Vec3(1, 0, 0), color);   // +x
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

double PlateCentreZ(const Scenario& scenario, int plate) {
  return BaseTopZ(scenario) + scenario.body.plates[plate].height;
}

Stage LayOutStage(const Scenario& scenario, double max_sliding, double max_table) {
  const auto& size = scenario.body.base.size;
  double max_radius = 0.0;
  for (const auto& plate : scenario.body.plates) max_radius = std::max(max_radius, plate.radius);
  Stage stage;
  // The table is long enough for the body to slide on and keeps a margin on either side.
  stage.table_length = std::max(1.6 * size[0], size[0] + 2 * max_sliding + 0.3);
  stage.table_width = std::max(size[1], 2 * max_radius) + 0.3;
  stage.foundation_length = stage.table_length + 2 * max_table;
  return stage;
}

void AppendScene(const Scenario& scenario, const Stage& stage, const BodyPose& pose, std::vector<Vertex>* out) {
  // Nearest first (plates, rods, base, table, foundation, ground): the depth test then rejects what
  // is hidden before it is shaded, which is most of the cost on a software rasterizer.
  const auto& size = scenario.body.base.size;
  const int plates = PlateCount(scenario);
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
  Box(out, Vec3(pose.base_x - size[0] / 2, -size[1] / 2, 0.0), Vec3(pose.base_x + size[0] / 2, size[1] / 2, size[2]),
      Palette::kBase);
  const double tw = stage.table_width / 2;
  Box(out, Vec3(pose.table_x - stage.table_length / 2, -tw, -stage.table_thickness),
      Vec3(pose.table_x + stage.table_length / 2, tw, 0.0), Palette::kTable);
  const double ground_z = stage.ground_z();
  const double fw = stage.table_width / 2 + 0.05;
  Box(out, Vec3(-stage.foundation_length / 2, -fw, ground_z), Vec3(stage.foundation_length / 2, fw, -stage.table_thickness),
      Palette::kFoundation);
  // The ground is not drawn: FrameRenderer clears to its lit colour (a level plane under one
  // directional light has one colour).
}

}  // namespace slidelab::render
