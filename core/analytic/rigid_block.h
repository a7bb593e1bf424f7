#pragma once
// Closed-form solutions of a rigid block on a moving table, the oracles the native formulations
// and the physics engines are tested against. All SI; phases in radians.

namespace slidelab::analytic {

// One slip episode of a rigid block under a_g = A sin(w t) (no ramp) with mu_s = mu_k = mu, starting
// from stick: it starts at the phase theta1 = asin(mu g / A) and ends at theta2, the root of
// A (cos theta1 - cos theta2) = mu g (theta2 - theta1). Valid while theta2 < pi + theta1.
struct SineSlipEpisode {
  double theta1 = 0.0;  // rad
  double theta2 = 0.0;  // rad
  // m, signed (the block lags a table accelerating in +x, so the first episode is negative):
  // D = [mu g (t2 - t1)^2 / 2 + A (sin t2 - sin t1) - A cos t1 (t2 - t1)] / w^2, t in phase
  // (the sliding s integrated over the episode from s'' = mu g - A sin(w t)).
  double slip = 0.0;
};
// Throws std::domain_error when A <= mu g (no slip) or the episode is not valid.
SineSlipEpisode RigidSineSlipEpisode(double amplitude, double omega, double mu, double gravity);

// Den Hartog's threshold for steady continuous two-way sliding under a sine: A = g sqrt(mu_s^2 + (pi mu_k / 2)^2).
double ContinuousSlidingThreshold(double mu_static, double mu_kinetic, double gravity);

// Newmark (1965): a rectangular pulse of acceleration a_p for t0 slides a block of yield acceleration
// a_y < a_p by u = V^2 / (2 a_y) (1 - a_y / a_p), V = a_p t0 (magnitude, m).
double NewmarkRectangularPulseSlip(double pulse_acceleration, double pulse_length, double yield_acceleration);

}  // namespace slidelab::analytic
