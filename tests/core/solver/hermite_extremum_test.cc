// The solver's first guess for a turn inside a step: the cubic Hermite interpolant's stationary point.
#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <string>
#include <random>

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

// The bisection the solver's peaks were first validated with (60 plain halvings of the slope's sign
// change): the reference the closed form is held to.
HermiteTurn PlainBisection(double value_a, double rate_a, double value_b, double rate_b, double h) {
  const double a = 6.0 * (value_a - value_b) + 3.0 * h * (rate_a + rate_b);
  const double b = 6.0 * (value_b - value_a) - h * (4.0 * rate_a + 2.0 * rate_b);
  const double c = h * rate_a;
  double low = 0.0, high = 1.0;
  const bool rising_at_low = c > 0.0;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (low + high);
    const double slope = (a * mid + b) * mid + c;
    if ((slope > 0.0) == rising_at_low) low = mid;
    else high = mid;
  }
  HermiteTurn turn;
  turn.fraction = 0.5 * (low + high);
  turn.curvature = (2.0 * a * turn.fraction + b) / (h * h);
  return turn;
}

TEST(HermiteStationaryPoint, AgreesWithThePlainBisectionToTheRootsConditioning) {
  // Over random steps, turns near either end, near-double roots and nearly linear slopes, the
  // closed form's root and the bisection's differ by no more than rounding can move the root:
  // 16 units of 2^-53 times its condition number (|A| s^2 + |B| s + |C|) / |p''(s)|, plus the
  // bisection's own resolution and one unit of s. The curvature follows to the same relative order.
  std::mt19937_64 random(18);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const double u = 0x1p-53;
  int compared = 0;
  double worst_ratio = 0.0;
  for (int trial = 0; trial < 200000; ++trial) {
    const double scale = std::pow(10.0, 6.0 * unit(random));
    const double h = std::pow(10.0, -3.0 + 2.0 * unit(random));
    double value_a = scale * unit(random), value_b = scale * unit(random);
    double rate_a = scale / h * unit(random), rate_b = scale / h * unit(random);
    switch (trial % 5) {
      case 1: rate_a *= 1e-9; break;                                        // turn just after the start
      case 2: rate_b *= 1e-9; break;                                        // just before the end
      case 3: value_b = value_a + 0.5 * h * (rate_a + rate_b); break;      // A = 0: a straight slope
      case 4: value_b = value_a + h * (rate_a + rate_b) / 2 + 1e-12 * scale; break;  // nearly so
      default: break;
    }
    if (!(rate_a * rate_b < 0.0)) rate_b = -rate_b;
    if (!(rate_a * rate_b < 0.0)) continue;
    const HermiteTurn fast = HermiteStationaryPoint(value_a, rate_a, value_b, rate_b, h);
    const HermiteTurn plain = PlainBisection(value_a, rate_a, value_b, rate_b, h);
    ASSERT_GT(fast.fraction, 0.0) << "trial " << trial;
    ASSERT_LT(fast.fraction, 1.0) << "trial " << trial;
    const double a = 6.0 * (value_a - value_b) + 3.0 * h * (rate_a + rate_b);
    const double b = 6.0 * (value_b - value_a) - h * (4.0 * rate_a + 2.0 * rate_b);
    const double c = h * rate_a;
    const double s = plain.fraction;
    const double condition = (std::abs(a) * s * s + std::abs(b) * s + std::abs(c)) / std::abs(2.0 * a * s + b);
    const double bound = 16.0 * u * condition + 0x1p-59 + u;
    const double difference = std::abs(fast.fraction - plain.fraction);
    ASSERT_LE(difference, bound) << "trial " << trial << ": " << fast.fraction << " vs " << plain.fraction;
    worst_ratio = std::max(worst_ratio, difference / bound);
    ASSERT_NEAR(fast.curvature, plain.curvature, 1e-9 * std::abs(plain.curvature) + std::abs(2.0 * a) * bound / (h * h))
        << "trial " << trial;
    ++compared;
  }
  EXPECT_GT(compared, 190000);
  RecordProperty("worst_difference_over_bound", std::to_string(worst_ratio));
}

}  // namespace
}  // namespace slidelab
