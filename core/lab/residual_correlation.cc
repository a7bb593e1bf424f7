#include "core/lab/residual_correlation.h"

#include <algorithm>
#include <cmath>

namespace slidelab {

double IntegratedAutocorrelationTime(const std::vector<double>& residuals) {
  const std::size_t n = residuals.size();
  if (n < 8) return 1.0;
  double mean = 0.0;
  for (double v : residuals) mean += v;
  mean /= static_cast<double>(n);
  auto autocovariance = [&](std::size_t k) {
    double sum = 0.0;
    for (std::size_t i = 0; i + k < n; ++i) sum += (residuals[i] - mean) * (residuals[i + k] - mean);
    return sum / static_cast<double>(n);
  };
  const double c0 = autocovariance(0);
  if (!(c0 > 0.0)) return 1.0;
  double tau = 1.0;
  for (std::size_t k = 1; k + 1 <= n / 4; k += 2) {
    const double pair = (autocovariance(k) + autocovariance(k + 1)) / c0;
    if (pair <= 0.0) break;
    tau += 2.0 * pair;
  }
  return std::max(1.0, tau);
}

double FQuantile95OneDof(double dof) {
  dof = std::max(1.0, dof);
  const double z = 1.959963984540054;  // the normal's 0.975 quantile
  const double z3 = z * z * z, z5 = z3 * z * z, z7 = z5 * z * z;
  const double t = z + (z3 + z) / (4.0 * dof) + (5.0 * z5 + 16.0 * z3 + 3.0 * z) / (96.0 * dof * dof) +
                   (3.0 * z7 + 19.0 * z5 + 17.0 * z3 - 15.0 * z) / (384.0 * dof * dof * dof);
  return t * t;
}

}  // namespace slidelab
