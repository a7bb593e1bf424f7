#pragma once
// A small bounded, robust Levenberg-Marquardt on Eigen (docs/lab-data.md says why not Ceres): minimizes
// sum_i huber(r_i(p)) over lower <= p <= upper, the Jacobian by finite differences, the Huber width
// k * 1.4826 * MAD(r) re-estimated at every accepted step (iteratively reweighted least squares).
// A point where the residual function refuses (returns false: e.g. a scenario rule such as
// mu_k <= mu_s) is treated as a rejected step.

#include <Eigen/Dense>

#include <functional>
#include <string>

namespace slidelab {

struct LeastSquaresProblem {
  // Residuals at p; false when p is not admissible.
  std::function<bool(const Eigen::VectorXd& p, Eigen::VectorXd* residuals)> residuals;
  Eigen::VectorXd lower, upper;  // bounds, in the parameters' units
  Eigen::VectorXd scale;         // > 0, a typical size of each parameter (finite-difference step and damping)
};

struct LmOptions {
  int max_iterations = 100;
  double huber_k = 1.345;         // Huber width in robust standard deviations (95 % efficiency for Gaussian noise)
  double relative_step = 1e-4;    // finite-difference step, times scale
  double cost_tolerance = 1e-9;   // stop when an accepted step lowers the cost by less than this fraction
  double step_tolerance = 1e-7;   // stop when every |step| / scale is below this
  // The Jacobian's columns on this many threads (the residual function must then be thread-safe):
  // for an LM that runs alone; the same numbers as on one.
  unsigned jacobian_threads = 1;
};

struct LmResult {
  Eigen::VectorXd p;
  Eigen::VectorXd standard_error;  // from s^2 (J^T W J)^-1 at the solution, in the parameters' units
  Eigen::MatrixXd covariance;
  double cost_initial = 0.0;       // sum of squared residuals, unweighted, at the start
  double cost_final = 0.0;         // the same at the solution
  int iterations = 0;
  int evaluations = 0;
  bool converged = false;
  std::string stop_reason;
};

// Throws std::invalid_argument when the start is outside the bounds or not admissible.
LmResult MinimizeRobustLeastSquares(const LeastSquaresProblem& problem, const Eigen::VectorXd& start,
                                    const LmOptions& options = {});

}  // namespace slidelab
