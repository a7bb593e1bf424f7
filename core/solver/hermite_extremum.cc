#include "core/solver/hermite_extremum.h"

#include <cmath>

namespace slidelab {

namespace {

// The root of A s^2 + B s + C in (0, 1), or NaN when none is found there.
double RootOfSlope(double a, double b, double c) {
  if (a == 0.0) return b != 0.0 ? -c / b : std::nan("");
  const double disc = b * b - 4.0 * a * c;
  if (disc < 0.0) return std::nan("");
  const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
  const double r1 = q / a, r2 = q != 0.0 ? c / q : r1;
  return (r1 > 0.0 && r1 < 1.0) ? r1 : r2;
}

// The sign change of A s^2 + B s + C over [0, 1] by 60 halvings: the fallback where the formula
// fails (rounding at a near-double root).
double BisectSlope(double a, double b, double c) {
  const bool rising_at_low = c > 0.0;
  double low = 0.0, high = 1.0;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (low + high);
    const double slope = (a * mid + b) * mid + c;
    if ((slope > 0.0) == rising_at_low) low = mid;
    else high = mid;
  }
  return 0.5 * (low + high);
}

}  // namespace

HermiteTurn HermiteStationaryPoint(double value_a, double rate_a, double value_b, double rate_b, double h) {
  // p(s), s in [0, 1], the cubic with p(0) = value_a, p(1) = value_b, p'(0) = h rate_a, p'(1) = h rate_b:
  // p'(s) = A s^2 + B s + C.
  const double a = 6.0 * (value_a - value_b) + 3.0 * h * (rate_a + rate_b);
  const double b = 6.0 * (value_b - value_a) - h * (4.0 * rate_a + 2.0 * rate_b);
  const double c = h * rate_a;
  // p' changes sign over [0, 1], so exactly one root lies inside. The quadratic formula in its
  // cancellation-free form gives it to a few units in the last place of s (the bisection this
  // replaced agreed to 1e-16 of the step; its evaluated signs are no more certain near the root).
  // Where rounding puts the formula's root outside (0, 1) (a double root at an end), bisection.
  const double root = RootOfSlope(a, b, c);
  HermiteTurn turn;
  turn.fraction = root > 0.0 && root < 1.0 ? root : BisectSlope(a, b, c);
  turn.curvature = (2.0 * a * turn.fraction + b) / (h * h);
  return turn;
}

}  // namespace slidelab
