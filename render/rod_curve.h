#pragma once
// A rod's deflected shape through the plate nodes: the cubic spline x(z) through (0, 0) and
// (height_i, deflection_i), clamped vertical at the base (x'(0) = 0, the rod is built into it) and
// free of moment at the top (x''(top) = 0), as a cantilever carrying point loads bends.

#include <vector>

namespace slidelab::render {

class RodCurve {
 public:
  // `heights` (m above the clamp, increasing, > 0) and `deflections` (m, same length, >= 1 node).
  // Throws std::invalid_argument when the heights do not increase from above zero.
  RodCurve(const std::vector<double>& heights, const std::vector<double>& deflections);
  double top() const { return z_.back(); }
  double x(double z) const;      // m, deflection at height z in [0, top]
  double slope(double z) const;  // dx/dz

 private:
  int Segment(double z) const;
  std::vector<double> z_, x_, second_;  // nodes (z_[0] = 0) and second derivatives at them
};

}  // namespace slidelab::render
