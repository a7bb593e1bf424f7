// The robust bounded Levenberg-Marquardt on problems whose answers are known.
#include "core/lab/levenberg_marquardt.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace slidelab {
namespace {

// y = a exp(-b t) on 200 points, Gaussian noise of 0.01 (seeded) and 5 gross outliers of +2.
struct DecayProblem {
  std::vector<double> t, y;
  DecayProblem() {
    std::mt19937 random(7);
    std::normal_distribution<double> noise(0.0, 0.01);
    for (int i = 0; i < 200; ++i) {
      t.push_back(0.025 * i);
      y.push_back(2.0 * std::exp(-0.7 * t.back()) + noise(random) + (i % 40 == 5 ? 2.0 : 0.0));
    }
  }
  LeastSquaresProblem Make(double upper_b) const {
    LeastSquaresProblem p;
    p.residuals = [this](const Eigen::VectorXd& q, Eigen::VectorXd* r) {
      if (q[1] > 1.5) return false;  // a rule of the model: refused, never evaluated
      r->resize(static_cast<Eigen::Index>(t.size()));
      for (std::size_t i = 0; i < t.size(); ++i) (*r)[i] = q[0] * std::exp(-q[1] * t[i]) - y[i];
      return true;
    };
    p.lower = Eigen::Vector2d(0.1, 0.01);
    p.upper = Eigen::Vector2d(10.0, upper_b);
    p.scale = Eigen::Vector2d(1.0, 1.0);
    return p;
  }
};

TEST(LevenbergMarquardt, RecoversParametersDespiteOutliers) {
  const DecayProblem problem;
  const LmResult fit = MinimizeRobustLeastSquares(problem.Make(5.0), Eigen::Vector2d(1.0, 0.2));
  EXPECT_TRUE(fit.converged) << fit.stop_reason;
  // Noise 0.01 on 200 points gives standard errors of about 0.002; the outliers would pull a plain
  // least-squares fit of a by about 0.05. 0.01 is five standard errors and a fifth of that pull.
  EXPECT_NEAR(fit.p[0], 2.0, 0.01);
  EXPECT_NEAR(fit.p[1], 0.7, 0.01);
  EXPECT_GT(fit.standard_error[0], 0.0);
  EXPECT_LT(fit.standard_error[0], 0.01);
  EXPECT_LT(fit.cost_final, fit.cost_initial);
}

TEST(LevenbergMarquardt, StaysWithinBounds) {
  const DecayProblem problem;
  const LmResult fit = MinimizeRobustLeastSquares(problem.Make(0.5), Eigen::Vector2d(1.0, 0.2));
  EXPECT_LE(fit.p[1], 0.5);
  EXPECT_NEAR(fit.p[1], 0.5, 1e-9);  // the optimum 0.7 lies beyond the bound: it ends on it
  EXPECT_THROW(MinimizeRobustLeastSquares(problem.Make(0.5), Eigen::Vector2d(1.0, 0.6)), std::invalid_argument);
}

TEST(LevenbergMarquardt, JacobianOnThreadsGivesTheSameFit) {
  // The columns are independent evaluations: on two threads the fit is the one-thread fit, bit for
  // bit (tolerance 0), with the same number of evaluations.
  const DecayProblem problem;
  const LmResult one = MinimizeRobustLeastSquares(problem.Make(5.0), Eigen::Vector2d(1.0, 0.2));
  LmOptions threaded;
  threaded.jacobian_threads = 2;
  const LmResult two = MinimizeRobustLeastSquares(problem.Make(5.0), Eigen::Vector2d(1.0, 0.2), threaded);
  EXPECT_EQ(one.p, two.p);
  EXPECT_EQ(one.covariance, two.covariance);
  EXPECT_EQ(one.cost_final, two.cost_final);
  EXPECT_EQ(one.evaluations, two.evaluations);
  EXPECT_EQ(one.iterations, two.iterations);
  EXPECT_GT(one.iterations, 1);
}

}  // namespace
}  // namespace slidelab
