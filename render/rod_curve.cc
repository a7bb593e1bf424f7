#include "render/rod_curve.h"

#include <algorithm>
#include <stdexcept>

namespace slidelab::render {

RodCurve::RodCurve(const std::vector<double>& heights, const std::vector<double>& deflections) {
  if (heights.empty() || heights.size() != deflections.size()) {
    throw std::invalid_argument("a rod curve needs one deflection per node height, and at least one node");
  }
  z_.push_back(0.0);
  x_.push_back(0.0);
  for (std::size_t i = 0; i < heights.size(); ++i) {
    if (!(heights[i] > z_.back())) throw std::invalid_argument("rod node heights must increase from above 0");
    z_.push_back(heights[i]);
    x_.push_back(deflections[i]);
  }
  // Tridiagonal system for the second derivatives M_0..M_n: clamped slope 0 at node 0, M_n = 0.
  const std::size_t n = z_.size() - 1;
  std::vector<double> lower(n + 1, 0.0), diagonal(n + 1, 0.0), upper(n + 1, 0.0), rhs(n + 1, 0.0);
  const double h0 = z_[1] - z_[0];
  diagonal[0] = 2 * h0;
  upper[0] = h0;
  rhs[0] = 6 * ((x_[1] - x_[0]) / h0 - 0.0);
  for (std::size_t i = 1; i < n; ++i) {
    const double a = z_[i] - z_[i - 1], b = z_[i + 1] - z_[i];
    lower[i] = a;
    diagonal[i] = 2 * (a + b);
    upper[i] = b;
    rhs[i] = 6 * ((x_[i + 1] - x_[i]) / b - (x_[i] - x_[i - 1]) / a);
  }
  diagonal[n] = 1.0;
  rhs[n] = 0.0;
  // Thomas algorithm (diagonally dominant, no pivoting needed).
  for (std::size_t i = 1; i <= n; ++i) {
    const double factor = lower[i] / diagonal[i - 1];
    diagonal[i] -= factor * upper[i - 1];
    rhs[i] -= factor * rhs[i - 1];
  }
  second_.assign(n + 1, 0.0);
  second_[n] = rhs[n] / diagonal[n];
  for (std::size_t i = n; i-- > 0;) second_[i] = (rhs[i] - upper[i] * second_[i + 1]) / diagonal[i];
}

int RodCurve::Segment(double z) const {
  const auto it = std::upper_bound(z_.begin(), z_.end(), z);
  const int index = static_cast<int>(it - z_.begin()) - 1;
  return std::clamp(index, 0, static_cast<int>(z_.size()) - 2);
}

double RodCurve::x(double z) const {
  const int i = Segment(z);
  const double h = z_[i + 1] - z_[i];
  const double a = (z_[i + 1] - z) / h, b = (z - z_[i]) / h;
  return a * x_[i] + b * x_[i + 1] + ((a * a * a - a) * second_[i] + (b * b * b - b) * second_[i + 1]) * h * h / 6;
}

double RodCurve::slope(double z) const {
  const int i = Segment(z);
  const double h = z_[i + 1] - z_[i];
  const double a = (z_[i + 1] - z) / h, b = (z - z_[i]) / h;
  return (x_[i + 1] - x_[i]) / h - (3 * a * a - 1) / 6 * h * second_[i] + (3 * b * b - 1) / 6 * h * second_[i + 1];
}

}  // namespace slidelab::render
