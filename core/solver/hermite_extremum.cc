#include "core/solver/hermite_extremum.h"

#include <cmath>

namespace slidelab {

HermiteTurn HermiteStationaryPoint(double value_a, double rate_a, double value_b, double rate_b, double h) {
  // p(s), s in [0, 1], the cubic with p(0) = value_a, p(1) = value_b, p'(0) = h rate_a, p'(1) = h rate_b:
  // p'(s) = A s^2 + B s + C.
  const double a = 6.0 * (value_a - value_b) + 3.0 * h * (rate_a + rate_b);
  const double b = 6.0 * (value_b - value_a) - h * (4.0 * rate_a + 2.0 * rate_b);
  const double c = h * rate_a;
  // p' changes sign over [0, 1], so exactly one root lies inside: bisect the quadratic (robust for
  // any A, and 60 halvings cost nothing beside the exact evaluations that follow).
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

}  // namespace slidelab
