// The rod's drawn shape: through the nodes, vertical at the clamp, no curvature at the free top.
#include "render/rod_curve.h"

#include <gtest/gtest.h>

namespace slidelab::render {
namespace {

TEST(RodCurve, PassesThroughTheNodesClampedAtTheBase) {
  const RodCurve curve({0.25, 0.50, 0.75}, {0.002, 0.006, 0.011});
  EXPECT_NEAR(curve.x(0.0), 0.0, 1e-15);
  EXPECT_NEAR(curve.x(0.25), 0.002, 1e-15);
  EXPECT_NEAR(curve.x(0.50), 0.006, 1e-15);
  EXPECT_NEAR(curve.x(0.75), 0.011, 1e-15);
  EXPECT_NEAR(curve.slope(0.0), 0.0, 1e-14);  // vertical at the clamp
  // Free end: no moment, so the slope is steady as the top is approached (second derivative 0).
  const double h = 1e-4;
  EXPECT_NEAR((curve.slope(0.75) - curve.slope(0.75 - h)) / h, 0.0, 1e-3);
  EXPECT_GT(curve.x(0.125), 0.0);  // bends between nodes, not straight segments from the clamp
  EXPECT_LT(curve.x(0.125), 0.001);
}

TEST(RodCurve, ReproducesACantileverUnderATipLoad) {
  // A tip load bends a cantilever as x = c (3 L z^2 - z^3): a cubic, clamped, with x''(L) = 0.
  const double length = 0.75, c = 0.01;
  const auto exact = [&](double z) { return c * (3 * length * z * z - z * z * z); };
  const RodCurve curve({0.25, 0.5, 0.75}, {exact(0.25), exact(0.5), exact(0.75)});
  for (double z = 0; z <= length; z += 0.05) EXPECT_NEAR(curve.x(z), exact(z), 1e-12) << z;
}

TEST(RodCurve, RejectsHeightsThatDoNotIncrease) {
  EXPECT_THROW(RodCurve({0.5, 0.25}, {0.0, 0.0}), std::invalid_argument);
  EXPECT_THROW(RodCurve({}, {}), std::invalid_argument);
}

}  // namespace
}  // namespace slidelab::render
