// The autocorrelation time and the F quantile that set the profile threshold (residual_correlation.h),
// against closed forms and tables.
#include "core/lab/residual_correlation.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

namespace slidelab {
namespace {

std::vector<double> Ar1(double phi, std::size_t n, std::uint32_t seed) {
  std::mt19937 random(seed);
  std::normal_distribution<double> unit(0.0, 1.0);
  std::vector<double> x(n);
  double v = 0.0;
  for (auto& e : x) e = v = phi * v + unit(random);
  return x;
}

TEST(IntegratedAutocorrelationTime, WhiteNoiseIsOneRow) {
  // Independent rows: tau = 1; the estimate of 40000 rows sums a few noisy lags, within 0.1.
  EXPECT_NEAR(IntegratedAutocorrelationTime(Ar1(0.0, 40000, 1)), 1.0, 0.1);
}

TEST(IntegratedAutocorrelationTime, MatchesTheClosedFormOfAnAr1Process) {
  // x_i = phi x_{i-1} + e_i: rho_k = phi^k, tau = (1 + phi) / (1 - phi) = 19 for phi 0.9; 40000 rows
  // (2000 tau) leave a statistical error of a few %; 10 % allowed.
  EXPECT_NEAR(IntegratedAutocorrelationTime(Ar1(0.9, 40000, 2)) / 19.0, 1.0, 0.10);
}

TEST(IntegratedAutocorrelationTime, ShortOrConstantSeriesAreOneRow) {
  EXPECT_EQ(IntegratedAutocorrelationTime({1.0, 2.0, 3.0}), 1.0);
  EXPECT_EQ(IntegratedAutocorrelationTime(std::vector<double>(100, 0.5)), 1.0);
}

TEST(FQuantile95OneDof, MatchesTheTable) {
  // scipy.stats.f.ppf(0.95, 1, dof): 6.6079 (5), 4.9646 (10), 3.9361 (100), 3.8424 (10000); the
  // expansion's stated accuracy, 0.3 %.
  EXPECT_NEAR(FQuantile95OneDof(5) / 6.6079, 1.0, 3e-3);
  EXPECT_NEAR(FQuantile95OneDof(10) / 4.9646, 1.0, 3e-3);
  EXPECT_NEAR(FQuantile95OneDof(100) / 3.9361, 1.0, 3e-3);
  EXPECT_NEAR(FQuantile95OneDof(10000) / 3.8424, 1.0, 3e-3);
}

}  // namespace
}  // namespace slidelab
