#include "core/rigid_block_kernel.h"

#include <algorithm>
#include <cmath>

namespace slidelab {

namespace {

// Smallest root in (0, h] of q(x) = c0 + c1 x + c2 x^2 where q(0) has the sign `sign` (or is zero
// with q'(0) of that sign) and the block stops when `sign * q` falls to zero; -1 when none.
double FirstStop(double c0, double c1, double c2, double h, double sign) {
  const double q_end = c0 + h * (c1 + h * c2);
  // The function is quadratic: it can reach zero and come back only around its vertex.
  double candidate = -1.0;
  if (sign * q_end <= 0.0) candidate = h;
  if (c2 != 0.0) {
    const double vertex = -c1 / (2.0 * c2);
    if (vertex > 0.0 && vertex < h) {
      const double q_vertex = c0 + vertex * (c1 + vertex * c2);
      if (sign * q_vertex <= 0.0) candidate = vertex;
    }
  }
  if (candidate < 0.0) return -1.0;
  // Bracketed in (0, candidate]: the root of the quadratic, by the stable formula, else bisection.
  const double disc = c1 * c1 - 4.0 * c2 * c0;
  double best = candidate;
  if (disc >= 0.0) {
    const double root_disc = std::sqrt(disc);
    const double q = -0.5 * (c1 + std::copysign(root_disc, c1));
    for (double x : {q != 0.0 ? c0 / q : -1.0, c2 != 0.0 ? q / c2 : (c1 != 0.0 ? -c0 / c1 : -1.0)}) {
      if (x > 0.0 && x <= best) best = x;
    }
  } else if (c2 == 0.0 && c1 != 0.0) {
    const double x = -c0 / c1;
    if (x > 0.0 && x <= best) best = x;
  }
  return best;
}

}  // namespace

RigidBlockSummary SlideRigidBlock(std::span<const double> a, double dt, const RigidBlockParameters& p,
                                  RigidBlockTrace* trace) {
  auto note = [&](double t, int kind) {
    if (!trace) return;
    trace->times.push_back(t);
    trace->kinds.push_back(kind);
  };
  RigidBlockSummary out;
  const double gx = p.gravity_along;
  // Slip starts downslope (+) when g_x - a_g exceeds the static limit, upslope (-) when a_g - g_x does.
  double s = 0.0, sv = 0.0;
  int direction = 0;  // 0 sticking, else sign of s'
  const std::size_t n = a.size();
  auto track = [&](double value) { out.max_abs = std::max(out.max_abs, std::abs(value)); };
  for (std::size_t i = 0; i + 1 <= n; ++i) {
    // The interval [t_i, t_i + dt] with a = a0 + slope x; past the last sample the table rests.
    const bool last = i + 1 == n;
    const double a0 = a[i];
    const double slope = last ? 0.0 : (a[i + 1] - a0) / dt;
    double x = 0.0;  // time into the interval
    const double h = last ? 0.0 : dt;
    while (true) {
      if (direction == 0) {
        // Excess of the driving force over the static limit, per unit mass, along the interval:
        // downslope e+ = (g_x - a) - limit, upslope e- = (a - g_x) - limit; slip when one is > 0.
        const double a_now = a0 + slope * x;
        if (gx - a_now > p.static_limit) direction = +1;
        else if (!p.downslope_only && a_now - gx > p.static_limit) direction = -1;
        else {
          if (last) break;
          const double a_end = a0 + slope * h;
          // The branch that crosses says the direction (at the crossing both sides are equal to rounding).
          double onset = -1.0;
          if (gx - a_end > p.static_limit && slope != 0.0) {
            onset = (gx - p.static_limit - a0) / slope;
            direction = +1;
          } else if (!p.downslope_only && a_end - gx > p.static_limit && slope != 0.0) {
            onset = (gx + p.static_limit - a0) / slope;
            direction = -1;
          }
          if (onset < 0.0) break;
          x = std::clamp(onset, x, h);
        }
        ++out.episodes;
        note(static_cast<double>(i) * dt + x, direction);
      }
      // Sliding in `direction`: s'' = g_x - direction * kinetic_limit - a(t).
      const double c = gx - direction * p.kinetic_limit;
      double b0 = c - (a0 + slope * x);  // s'' at x
      // At an onset with mu_s = mu_k, s'' is zero in exact arithmetic; rounding must not give it the
      // sign that stops the slip the instant it starts.
      if (sv == 0.0 && direction * b0 < 0.0 && std::abs(b0) <= 1e-12 * (std::abs(a0) + std::abs(c) + 1.0)) b0 = 0.0;
      if (last) {
        // The table rests: constant deceleration until it stops, or it never does.
        if (direction * c >= 0.0) {
          out.came_to_rest = false;
          break;
        }
        const double t_stop = -sv / c;
        s += sv * t_stop + 0.5 * c * t_stop * t_stop;
        sv = 0.0;
        track(s);
        direction = 0;
        break;
      }
      const double span = h - x;
      // s'(x + y) = sv + b0 y - slope y^2 / 2.
      const double stop = FirstStop(sv, b0, -0.5 * slope, span, direction);
      const double y = stop > 0.0 ? stop : span;
      s += y * (sv + y * (0.5 * b0 - slope * y / 6.0));
      sv = stop > 0.0 ? 0.0 : sv + y * (b0 - 0.5 * slope * y);
      track(s);
      x += y;
      if (stop < 0.0) break;
      note(static_cast<double>(i) * dt + x, 0);
      direction = 0;  // stopped: test for sticking (or an immediate reversal) at once
      if (x >= h) break;
    }
    if (!out.came_to_rest) break;
  }
  out.permanent = s;
  return out;
}

}  // namespace slidelab
