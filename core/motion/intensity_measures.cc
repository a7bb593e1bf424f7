#include "core/motion/intensity_measures.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/model/scenario.h"

namespace slidelab {

namespace {

// int_0^tau (a0 + slope s)^2 ds over part of one interval.
double SquareIntegral(double a0, double slope, double tau) {
  return tau * (a0 * a0 + a0 * slope * tau + slope * slope * tau * tau / 3.0);
}

// int_{t_i}^{t_i+1} a^2 dt of a linear a: the running integral's increments, in one place so that
// every pass adds the same numbers in the same order.
double IntervalSquare(double a0, double a1, double dt) { return dt * (a0 * a0 + a0 * a1 + a1 * a1) / 3.0; }

// The time inside interval i (from t_i, where the running int a^2 dt is `before`) at which it
// reaches `target` (it is a monotone cubic there: bisection to the last bit).
double TimeInInterval(std::span<const double> a, double dt, std::size_t i, double before, double target) {
  if (i + 1 >= a.size()) return static_cast<double>(a.size() - 1) * dt;
  const double slope = (a[i + 1] - a[i]) / dt;
  const double needed = target - before;
  double low = 0.0;
  double high = dt;
  for (int iteration = 0; iteration < 60; ++iteration) {
    const double mid = 0.5 * (low + high);
    (SquareIntegral(a[i], slope, mid) < needed ? low : high) = mid;
  }
  return static_cast<double>(i) * dt + 0.5 * (low + high);
}

// The significant duration from a second pass over the running integral (total its end): the
// interval where it first reaches 5 % and 95 % of the total. No array of it is kept.
double SignificantDuration(std::span<const double> a, double dt, double total) {
  const double targets[2] = {0.05 * total, 0.95 * total};
  double times[2] = {0.0, 0.0};
  int found = 0;
  double running = 0.0;
  for (std::size_t i = 0; i + 1 < a.size() && found < 2; ++i) {
    const double next = running + IntervalSquare(a[i], a[i + 1], dt);
    while (found < 2 && next >= targets[found]) {
      times[found] = TimeInInterval(a, dt, i, running, targets[found]);
      ++found;
    }
    running = next;
  }
  // Reached only at the last sample (rounding): the record's end, as before.
  for (; found < 2; ++found) times[found] = static_cast<double>(a.size() - 1) * dt;
  return times[1] - times[0];
}

// Over one interval from (u0, v0) under a0 + slope tau: the largest |u| where v = v0 + a0 tau +
// slope tau^2 / 2 crosses zero inside (0, dt), or 0 when it does not.
double DisplacementExtremumInside(double u0, double v0, double a0, double slope, double dt) {
  double roots[2];
  int count = 0;
  if (std::abs(slope) * dt < 1e-12 * (std::abs(a0) + std::abs(slope) * dt) || slope == 0.0) {
    if (a0 != 0.0) roots[count++] = -v0 / a0;
  } else {
    const double discriminant = a0 * a0 - 2.0 * slope * v0;
    if (discriminant >= 0.0) {
      const double root = std::sqrt(discriminant);
      roots[count++] = (-a0 + root) / slope;
      roots[count++] = (-a0 - root) / slope;
    }
  }
  double peak = 0.0;
  for (int k = 0; k < count; ++k) {
    const double tau = roots[k];
    if (!(tau > 0.0 && tau < dt)) continue;
    peak = std::max(peak, std::abs(u0 + tau * (v0 + tau * (a0 / 2.0 + tau * slope / 6.0))));
  }
  return peak;
}

}  // namespace

RecordIntensity ComputeIntensity(std::span<const double> a, double dt, IntensitySelection which) {
  RecordIntensity out;
  if (a.empty()) return out;
  double velocity = 0.0;
  double displacement = 0.0;
  double total = 0.0;  // int_0^t a^2 dt
  out.pga = std::abs(a[0]);
  const bool kinematics = which.pgv || which.pgd;
  const bool square = which.arias || which.d5_95;
  for (std::size_t i = 0; i + 1 < a.size(); ++i) {
    const double a0 = a[i];
    const double a1 = a[i + 1];
    out.pga = std::max(out.pga, std::abs(a1));
    if (kinematics) {
      // v is quadratic over the interval; its extremum inside is where a crosses zero.
      if (which.pgv && ((a0 < 0.0 && a1 > 0.0) || (a0 > 0.0 && a1 < 0.0))) {
        const double tau = a0 / (a0 - a1) * dt;
        out.pgv = std::max(out.pgv, std::abs(velocity + 0.5 * a0 * tau));
      }
      if (which.pgd) {
        const double slope = (a1 - a0) / dt;
        out.pgd = std::max(out.pgd, DisplacementExtremumInside(displacement, velocity, a0, slope, dt));
        displacement += dt * (velocity + dt * (a0 / 2.0 + dt * slope / 6.0));
        out.pgd = std::max(out.pgd, std::abs(displacement));
      }
      velocity += 0.5 * (a0 + a1) * dt;
      out.pgv = std::max(out.pgv, std::abs(velocity));
    }
    if (square) total += IntervalSquare(a0, a1, dt);
  }
  if (!which.pgv) out.pgv = 0.0;
  if (which.arias) out.arias = std::numbers::pi / (2.0 * kStandardGravity) * total;
  if (which.d5_95 && total > 0.0) out.d5_95 = SignificantDuration(a, dt, total);
  return out;
}

}  // namespace slidelab
