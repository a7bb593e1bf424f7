#pragma once
// The profile of one parameter of a least-squares fit (docs/lab-data.md, "Profiles and intervals"):
// the parameter is held at values stepping away from the optimum on each side, the others re-fitted
// by the same Levenberg-Marquardt at each point (warm-started from the previous one), until the cost
// rise crosses the interval's threshold or the bound is reached. The interval's ends are where
// the cost rise crosses the threshold (sqrt of the rise interpolated linearly: exact for a quadratic).

#include <Eigen/Dense>

#include <cmath>
#include <vector>

#include "core/lab/levenberg_marquardt.h"

namespace slidelab {

struct ProfileSide {
  std::vector<double> values, costs;  // outward from the optimum (which is not included)
  double end = 0.0;     // the interval's end on this side
  bool open = false;    // the cost stays below optimum + threshold up to the bound
  int evaluations = 0;  // residual evaluations
  Eigen::VectorXd best;  // the re-fitted unknowns at the side's lowest cost (empty without a point)
  double best_cost = INFINITY;
};

// `direction` +1 or -1; `first_step` > 0 in the parameter's units (the steps grow by 3 from it).
// A point the residuals refuse from every start tried (the previous point's solution, then the others
// scaled with the held parameter, e.g. mu_k with mu_s) ends the side as a wall, not open.
ProfileSide ProfileOneSide(const LeastSquaresProblem& problem, const Eigen::VectorXd& optimum, double optimum_cost,
                           Eigen::Index k, int direction, double first_step, double threshold, const LmOptions& options);

}  // namespace slidelab
