// The solver's first guess for a turn inside a step: the cubic Hermite interpolant's stationary point.
#include <gtest/gtest.h>

#include <cmath>

#include "core/solver/hermite_extremum.h"

namespace slidelab {
namespace {

TEST(HermiteStationaryPoint, IsExactForACubic) {
  // p(t) = (t - 0.3)(t - 2)^2 over [0, 1.2] (step h = 1.2): p'(t) = (t - 2)(3 t - 2.6), a turn at
  // t = 2.6/3 with p'' = 6 t - 8.6. The interpolant of a cubic is the cubic: to rounding.
  auto p = [](double t) { return (t - 0.3) * (t - 2) * (t - 2); };
  auto rate = [](double t) { return (t - 2) * (3 * t - 2.6); };
  const double h = 1.2;
  const HermiteTurn turn = HermiteStationaryPoint(p(0), rate(0), p(h), rate(h), h);
  const double t_turn = 2.6 / 3.0;
  EXPECT_NEAR(turn.fraction * h, t_turn, 1e-14);
  EXPECT_NEAR(turn.curvature, 6 * t_turn - 8.6, 1e-12);
}

TEST(HermiteStationaryPoint, GuessesASineCrestWithinAFractionOfTheStep) {
  // sin over a tenth of its period around the crest at pi/2: the cubic's slope is off by O(h^3), so
  // the guess lies within a small fraction of the step (bound 5e-3 h, measured 2.7e-3 h); the
  // solver's Newton step on the exact solution then takes it the rest of the way.
  const double h = 2 * M_PI / 10, a = M_PI / 2 - 0.3 * h, b = a + h;
  const HermiteTurn turn = HermiteStationaryPoint(std::sin(a), std::cos(a), std::sin(b), std::cos(b), h);
  EXPECT_NEAR(a + turn.fraction * h, M_PI / 2, 5e-3 * h);
  EXPECT_NEAR(turn.curvature, -1.0, 0.05);  // -sin at the crest
}

}  // namespace
}  // namespace slidelab
