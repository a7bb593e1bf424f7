#include "core/solver/hermite_extremum.h"

#include <cmath>
#include <cstdint>

namespace slidelab {

namespace {

// The halvings of the bisection, and how many of them are exact: up to 53 the bracket's ends are
// multiples of 2^-k whose sum needs at most 53 bits, so every midpoint is the dyadic number itself.
constexpr int kHalvings = 60;
constexpr int kExactHalvings = 53;

// The root of A s^2 + B s + C in (0, 1) (p' changes sign there), by the quadratic formula: only a
// guess of where the bisection will go, so its rounding does not matter.
double RootGuess(double a, double b, double c) {
  double root = 0.5;
  if (std::abs(a) <= 1e-12 * (std::abs(b) + std::abs(c))) {
    if (b != 0.0) root = -c / b;
  } else {
    const double disc = b * b - 4.0 * a * c;
    if (disc >= 0.0) {
      const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
      const double r1 = q / a, r2 = q != 0.0 ? c / q : r1;
      root = (r1 > 0.0 && r1 < 1.0) ? r1 : r2;
    }
  }
  if (!(root > 0.0)) root = 0.0;  // also a NaN
  if (root > 1.0 - 0x1p-53) root = 1.0 - 0x1p-53;
  return root;
}

}  // namespace

HermiteTurn HermiteStationaryPoint(double value_a, double rate_a, double value_b, double rate_b, double h) {
  // p(s), s in [0, 1], the cubic with p(0) = value_a, p(1) = value_b, p'(0) = h rate_a, p'(1) = h rate_b:
  // p'(s) = A s^2 + B s + C.
  const double a = 6.0 * (value_a - value_b) + 3.0 * h * (rate_a + rate_b);
  const double b = 6.0 * (value_b - value_a) - h * (4.0 * rate_a + 2.0 * rate_b);
  const double c = h * rate_a;
  // p' changes sign over [0, 1], so exactly one root lies inside: bisect the quadratic (robust for
  // any A). The bisection is the definition; it is computed fast without changing one bit of it:
  // the path it would take towards the quadratic formula's root is the binary expansion of that
  // root, so the exact halvings' midpoints are known at once and checked together (independent
  // evaluations, no chain of unpredictable branches); from the first midpoint where the evaluated
  // sign disagrees (or after the exact halvings) the plain bisection carries on from that bracket.
  const bool rising_at_low = c > 0.0;
  // The guess is in [0, 1 - 2^-53], so times 2^53 (exact) it is an integer plus a fraction.
  const std::int64_t path = static_cast<std::int64_t>(RootGuess(a, b, c) * 0x1p53);
  static_assert(kExactHalvings == 53, "0x1p53 above is 2^kExactHalvings");
  double low = 0.0, high = 1.0;
  int i = 0;
  double scale = 0.5;  // 2^-(i+1)
  for (; i < kExactHalvings; ++i, scale *= 0.5) {
    // Before halving i the bracket is [L, L + 1] 2^-i with L the path's first i bits.
    const std::int64_t next = path >> (kExactHalvings - i - 1);  // 2 L, or 2 L + 1 where the path goes up
    const double mid = static_cast<double>(next | 1) * scale;
    const bool guess_low = (next & 1) != 0;
    const double slope = (a * mid + b) * mid + c;
    if (((slope > 0.0) == rising_at_low) != guess_low) break;
  }
  if (i > 0) {
    // scale is 2^-(i+1) here; the bracket's ends are multiples of 2^-i (exact products).
    const std::int64_t left = path >> (kExactHalvings - i);
    low = static_cast<double>(left) * (2.0 * scale);
    high = static_cast<double>(left + 1) * (2.0 * scale);
  }
  for (; i < kHalvings; ++i) {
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
