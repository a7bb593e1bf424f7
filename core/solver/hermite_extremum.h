#pragma once
// Where a smooth channel turns inside a step, from its values and rates at the step's ends: the
// stationary point of the cubic Hermite interpolant, the starting guess the solver then refines on
// the exact solution (sliding_solver.cc: peaks between rows).

namespace slidelab {

struct HermiteTurn {
  double fraction = 0.5;   // of the step, in (0, 1)
  double curvature = 0.0;  // the interpolant's second derivative there, unit/s^2
};

// Requires rate_a and rate_b of opposite signs (so one stationary point lies inside); h in s.
HermiteTurn HermiteStationaryPoint(double value_a, double rate_a, double value_b, double rate_b, double h);

}  // namespace slidelab
