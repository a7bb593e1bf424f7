#include "core/lab/levenberg_marquardt.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "core/base/parallel_for.h"

namespace slidelab {

namespace {

double Median(std::vector<double> x) {
  const std::size_t mid = x.size() / 2;
  std::nth_element(x.begin(), x.begin() + mid, x.end());
  return x[mid];
}

// Huber width: k robust standard deviations (1.4826 MAD is sigma for Gaussian residuals).
double HuberWidth(const Eigen::VectorXd& r, double k) {
  std::vector<double> values(r.data(), r.data() + r.size());
  const double median = Median(values);
  for (double& v : values) v = std::abs(v - median);
  const double sigma = 1.4826 * Median(values);
  const double floor = 1e-12 * std::max(1.0, r.cwiseAbs().maxCoeff());
  return k * std::max(sigma, floor);
}

double RobustCost(const Eigen::VectorXd& r, double width) {
  double cost = 0.0;
  for (Eigen::Index i = 0; i < r.size(); ++i) {
    const double a = std::abs(r[i]);
    cost += a <= width ? 0.5 * a * a : width * (a - 0.5 * width);
  }
  return cost;
}

Eigen::VectorXd HuberWeights(const Eigen::VectorXd& r, double width) {
  Eigen::VectorXd w(r.size());
  for (Eigen::Index i = 0; i < r.size(); ++i) w[i] = std::abs(r[i]) <= width ? 1.0 : width / std::abs(r[i]);
  return w;
}

}  // namespace

LmResult MinimizeRobustLeastSquares(const LeastSquaresProblem& problem, const Eigen::VectorXd& start,
                                    const LmOptions& options) {
  const Eigen::Index n = start.size();
  LmResult result;
  auto evaluate = [&](const Eigen::VectorXd& p, Eigen::VectorXd* r) {
    ++result.evaluations;
    return problem.residuals(p, r);
  };
  for (Eigen::Index j = 0; j < n; ++j) {
    if (start[j] < problem.lower[j] || start[j] > problem.upper[j]) {
      throw std::invalid_argument("parameter " + std::to_string(j) + " starts outside its bounds");
    }
  }
  Eigen::VectorXd p = start, r;
  if (!evaluate(p, &r)) throw std::invalid_argument("the starting point is not admissible");
  result.cost_initial = r.squaredNorm();
  double width = HuberWidth(r, options.huber_k);
  double cost = RobustCost(r, width);
  double lambda = 1e-3;
  Eigen::MatrixXd jacobian(r.size(), n);

  // Forward differences, backward where the forward point is out of bounds or refused; each column
  // on its own (options.jacobian_threads share them).
  auto jacobian_column = [&](Eigen::Index j, int* evaluations) {
    Eigen::VectorXd q, rq;
    const double h = options.relative_step * problem.scale[j];
    jacobian.col(j).setZero();
    for (double sign : {1.0, -1.0}) {
      q = p;
      q[j] += sign * h;
      if (q[j] < problem.lower[j] || q[j] > problem.upper[j]) continue;
      ++*evaluations;
      if (!problem.residuals(q, &rq)) continue;
      jacobian.col(j) = (rq - r) / (sign * h);
      break;
    }
  };
  auto compute_jacobian = [&] {
    std::vector<int> evaluations(static_cast<std::size_t>(n), 0);
    ParallelFor(static_cast<int>(n), std::max(1u, options.jacobian_threads),
                [&](int j) { jacobian_column(j, &evaluations[static_cast<std::size_t>(j)]); });
    for (int e : evaluations) result.evaluations += e;
  };

  for (result.iterations = 0; result.iterations < options.max_iterations; ++result.iterations) {
    compute_jacobian();
    // In parameters divided by their scale, so that the damping's floor compares like with like: a
    // parameter the residuals barely see (e.g. mu_s while mu_s = mu_k, where the friction does not jump
    // at a slip start) then moves little instead of by the ratio of two round-off-sized numbers.
    const Eigen::VectorXd w = HuberWeights(r, width);
    const Eigen::MatrixXd scaled = jacobian * problem.scale.asDiagonal();
    const Eigen::MatrixXd normal = scaled.transpose() * w.asDiagonal() * scaled;
    const Eigen::VectorXd gradient = scaled.transpose() * (w.asDiagonal() * r);
    const Eigen::VectorXd diagonal = normal.diagonal().cwiseMax(1e-4 * std::max(1e-300, normal.diagonal().maxCoeff()));
    bool accepted = false;
    bool small_step = false;
    Eigen::VectorXd q, rq;
    double trial_cost = cost;
    while (lambda < 1e12) {
      Eigen::MatrixXd damped = normal;
      damped.diagonal() += lambda * diagonal;
      const Eigen::VectorXd step = (-damped.ldlt().solve(gradient)).cwiseProduct(problem.scale);
      q = (p + step).cwiseMax(problem.lower).cwiseMin(problem.upper);
      if (((q - p).array() / problem.scale.array()).abs().maxCoeff() < options.step_tolerance) {
        small_step = true;
        break;
      }
      if (evaluate(q, &rq)) {
        trial_cost = RobustCost(rq, width);
        if (trial_cost < cost) {
          accepted = true;
          break;
        }
      }
      lambda *= 10.0;
    }
    if (!accepted) {
      result.converged = small_step;
      result.stop_reason = small_step ? "the step became smaller than the step tolerance" : "no step lowers the cost";
      break;
    }
    lambda = std::max(lambda / 10.0, 1e-12);
    const double decrease = (cost - trial_cost) / std::max(cost, 1e-300);
    p = q;
    r = rq;
    width = HuberWidth(r, options.huber_k);
    cost = RobustCost(r, width);
    if (decrease < options.cost_tolerance) {
      result.converged = true;
      result.stop_reason = "the cost decrease became smaller than the cost tolerance";
      ++result.iterations;
      break;
    }
  }
  if (result.stop_reason.empty()) result.stop_reason = "the iteration limit was reached";

  // Uncertainty at the solution: s^2 (J^T W J)^-1 with s^2 the weighted residual variance.
  compute_jacobian();
  const Eigen::VectorXd w = HuberWeights(r, width);
  const Eigen::MatrixXd normal = jacobian.transpose() * w.asDiagonal() * jacobian;
  const double dof = std::max<double>(1.0, static_cast<double>(r.size() - n));
  const double s2 = (w.array() * r.array().square()).sum() / dof;
  result.covariance = s2 * normal.completeOrthogonalDecomposition().pseudoInverse();
  result.standard_error = result.covariance.diagonal().cwiseMax(0.0).cwiseSqrt();
  result.p = p;
  result.cost_final = r.squaredNorm();
  return result;
}

}  // namespace slidelab
