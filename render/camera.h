#pragma once
// A fixed perspective camera that looks at a box of world space (everything a tile shows over the
// whole run) from the front, to the left and above, and is fitted so the box fills a given
// rectangle of the tile (in normalized device coordinates, -1..1, y up).

#include <Eigen/Dense>

namespace slidelab::render {

struct WorldBox {
  Eigen::Vector3d lo, hi;  // m
};

struct NdcRect {
  double x0 = -1, y0 = -1, x1 = 1, y1 = 1;
};

struct Camera {
  Eigen::Matrix4d view_projection = Eigen::Matrix4d::Identity();
  Eigen::Vector3d eye = Eigen::Vector3d::Zero();  // m, for the specular highlight
  // Normalized device coordinates of a world point (x right, y up, each -1..1 inside the tile).
  Eigen::Vector3d ToNdc(const Eigen::Vector3d& world) const;
};

// `aspect` is the tile's width over its height.
Camera FitCamera(const WorldBox& box, double aspect, const NdcRect& target);

}  // namespace slidelab::render
