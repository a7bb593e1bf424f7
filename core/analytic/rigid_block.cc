#include "core/analytic/rigid_block.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace slidelab::analytic {

SineSlipEpisode RigidSineSlipEpisode(double A, double w, double mu, double g) {
  if (!(A > mu * g)) throw std::domain_error("the table acceleration never reaches the yield acceleration");
  SineSlipEpisode episode;
  episode.theta1 = std::asin(mu * g / A);
  const double t1 = episode.theta1;
  // f(t2) = A (cos t1 - cos t2) - mu g (t2 - t1): zero at t1 with f' = A sin t1 - mu g = 0 there
  // (a double root), positive just after, and negative again before pi + t1 when valid: bisect.
  auto f = [&](double t2) { return A * (std::cos(t1) - std::cos(t2)) - mu * g * (t2 - t1); };
  double lo = t1 + 1e-6, hi = std::numbers::pi + t1;
  if (!(f(lo) > 0.0) || !(f(hi) < 0.0)) throw std::domain_error("the slip does not end before pi + theta1");
  for (int i = 0; i < 200 && hi - lo > 1e-15; ++i) {
    const double mid = 0.5 * (lo + hi);
    (f(mid) > 0.0 ? lo : hi) = mid;
  }
  episode.theta2 = 0.5 * (lo + hi);
  const double d = episode.theta2 - t1;
  episode.slip = (mu * g * d * d / 2.0 + A * (std::sin(episode.theta2) - std::sin(t1)) - A * std::cos(t1) * d) / (w * w);
  return episode;
}

double ContinuousSlidingThreshold(double mu_static, double mu_kinetic, double g) {
  const double half_pi_mu = std::numbers::pi * mu_kinetic / 2.0;
  return g * std::sqrt(mu_static * mu_static + half_pi_mu * half_pi_mu);
}

double NewmarkRectangularPulseSlip(double a_p, double t0, double a_y) {
  const double v = a_p * t0;
  return v * v / (2.0 * a_y) * (1.0 - a_y / a_p);
}

}  // namespace slidelab::analytic
