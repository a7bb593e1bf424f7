#include "render/camera.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace slidelab::render {

namespace {

constexpr double kVerticalFieldOfViewDeg = 28.0;

Eigen::Matrix4d LookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target, const Eigen::Vector3d& up) {
  const Eigen::Vector3d f = (target - eye).normalized();
  const Eigen::Vector3d s = f.cross(up).normalized();
  const Eigen::Vector3d u = s.cross(f);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.row(0).head<3>() = s;
  m.row(1).head<3>() = u;
  m.row(2).head<3>() = -f;
  m(0, 3) = -s.dot(eye);
  m(1, 3) = -u.dot(eye);
  m(2, 3) = f.dot(eye);
  return m;
}

Eigen::Matrix4d Perspective(double fovy_rad, double aspect, double near, double far) {
  const double f = 1.0 / std::tan(fovy_rad / 2);
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  m(0, 0) = f / aspect;
  m(1, 1) = f;
  m(2, 2) = (far + near) / (near - far);
  m(2, 3) = 2 * far * near / (near - far);
  m(3, 2) = -1;
  return m;
}

struct Bounds {
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
};

Bounds ProjectCorners(const Camera& camera, const WorldBox& box) {
  Bounds b;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d corner(i & 1 ? box.hi.x() : box.lo.x(), i & 2 ? box.hi.y() : box.lo.y(),
                                 i & 4 ? box.hi.z() : box.lo.z());
    const Eigen::Vector3d ndc = camera.ToNdc(corner);
    b.x0 = std::min(b.x0, ndc.x());
    b.x1 = std::max(b.x1, ndc.x());
    b.y0 = std::min(b.y0, ndc.y());
    b.y1 = std::max(b.y1, ndc.y());
  }
  return b;
}

Camera MakeCamera(const WorldBox& box, double aspect, double distance) {
  const Eigen::Vector3d centre = (box.lo + box.hi) / 2;
  // From the front (-y), a little to the left (-x) and above: x motion reads left-right on screen.
  const Eigen::Vector3d direction = Eigen::Vector3d(-0.40, -1.0, 0.50).normalized();
  Camera camera;
  camera.eye = centre + distance * direction;
  const double radius = (box.hi - box.lo).norm() / 2;
  const double near = std::max(0.01, distance - 2 * radius), far = distance + 10 * radius + 20;
  camera.view_projection = Perspective(kVerticalFieldOfViewDeg * std::numbers::pi / 180, aspect, near, far) *
                           LookAt(camera.eye, centre, Eigen::Vector3d(0, 0, 1));
  return camera;
}

}  // namespace

Eigen::Vector3d Camera::ToNdc(const Eigen::Vector3d& world) const {
  const Eigen::Vector4d clip = view_projection * world.homogeneous();
  return clip.head<3>() / clip.w();
}

Camera FitCamera(const WorldBox& box, double aspect, const NdcRect& target) {
  const double width = target.x1 - target.x0, height = target.y1 - target.y0;
  // The largest distance is the smallest picture: find the nearest distance at which the box fits.
  const double size = (box.hi - box.lo).norm();
  double near = 0.6 * size, far = 50 * size + 1;
  for (int i = 0; i < 60; ++i) {
    const double mid = (near + far) / 2;
    const Bounds b = ProjectCorners(MakeCamera(box, aspect, mid), box);
    const bool fits = b.x1 - b.x0 <= width && b.y1 - b.y0 <= height;
    (fits ? far : near) = mid;
  }
  Camera camera = MakeCamera(box, aspect, far);
  // Shift the picture in clip space so the box's projection is centred on the target rectangle.
  const Bounds b = ProjectCorners(camera, box);
  Eigen::Matrix4d shift = Eigen::Matrix4d::Identity();
  shift(0, 3) = (target.x0 + target.x1) / 2 - (b.x0 + b.x1) / 2;
  shift(1, 3) = (target.y0 + target.y1) / 2 - (b.y0 + b.y1) / 2;
  camera.view_projection = shift * camera.view_projection;
  return camera;
}

}  // namespace slidelab::render
