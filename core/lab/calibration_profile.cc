#include "core/lab/calibration_profile.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace slidelab {

ProfileSide ProfileOneSide(const LeastSquaresProblem& problem, const Eigen::VectorXd& optimum, double optimum_cost,
                           Eigen::Index k, int direction, double first_step, double threshold, const LmOptions& options) {
  ProfileSide side;
  const double bound = direction > 0 ? problem.upper[k] : problem.lower[k];
  side.end = bound;
  side.open = true;
  Eigen::VectorXd previous = optimum;
  double previous_value = optimum[k], previous_rise = 0.0;
  constexpr int kMaxPoints = 8;
  double step = first_step;
  for (int point = 0; point < kMaxPoints; ++point, step *= 3.0) {
    if (previous_value == bound) break;
    double value = optimum[k] + direction * step;
    if ((value - bound) * direction >= 0.0) value = bound;
    LeastSquaresProblem held = problem;
    held.lower[k] = held.upper[k] = value;
    // Starts: the previous point's solution, then with the others scaled as the held one moved.
    Eigen::VectorXd first = previous;
    first[k] = value;
    Eigen::VectorXd scaled = first;
    const double ratio = previous_value != 0.0 ? value / previous_value : 1.0;
    for (Eigen::Index j = 0; j < static_cast<Eigen::Index>(problem.scale.size()); ++j) {
      if (j != k && problem.lower[j] > 0.0) {  // positive parameters, not the lags
        scaled[j] = std::clamp(scaled[j] * ratio, problem.lower[j], problem.upper[j]);
      }
    }
    bool fitted = false;
    LmResult fit;
    for (const Eigen::VectorXd* start : {&first, &scaled}) {
      try {
        fit = MinimizeRobustLeastSquares(held, *start, options);
        side.evaluations += fit.evaluations;
        fitted = true;
        break;
      } catch (const std::invalid_argument&) {
        ++side.evaluations;  // refused at the start
      }
    }
    if (!fitted) {  // a scenario rule: the profile cannot go further on this side
      side.end = previous_value;
      side.open = false;
      break;
    }
    if (fit.cost_final < side.best_cost) side.best_cost = fit.cost_final, side.best = fit.p;
    const double rise = std::max(0.0, fit.cost_final - optimum_cost);
    side.values.push_back(value);
    side.costs.push_back(fit.cost_final);
    if (side.open && rise >= threshold) {
      // sqrt(rise) is linear in the distance for a quadratic profile.
      const double a = std::sqrt(previous_rise), b = std::sqrt(rise), t = std::sqrt(threshold);
      const double f = b > a ? (t - a) / (b - a) : 1.0;
      side.end = previous_value + f * (value - previous_value);
      side.open = false;
    }
    // The end is bracketed by this point and the previous one: points further out would only draw
    // the profile (each a re-fit of the others), not move the interval.
    if (!side.open) break;
    previous = fit.p;
    previous_value = value;
    previous_rise = rise;
  }
  return side;
}

}  // namespace slidelab
