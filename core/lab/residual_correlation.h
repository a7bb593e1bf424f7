#pragma once
// How far a fit's residuals are from independent (docs/lab-data.md, "Profiles and intervals"): the
// noise a model driven by a noisy table channel leaves, and its error, are filtered by the body's
// dynamics, so neighbouring residuals are alike and a cost rise that would be significant for
// independent rows is not. The profile threshold is inflated by the integrated autocorrelation time.

#include <vector>

namespace slidelab {

// 1 + 2 sum_k rho_k over the lags k >= 1 of the initial positive sequence (Geyer: the sum stops at the
// first pair rho_k + rho_{k+1} <= 0, at most rows / 4): the number of rows worth one independent one.
// >= 1; 1 for fewer than 8 rows.
double IntegratedAutocorrelationTime(const std::vector<double>& residuals);

// The 95 % quantile of F(1, dof), the square of Student's t at 0.975 (Cornish-Fisher expansion about
// the normal's 1.96; within 0.3 % of the exact value from dof 5 on, 1.5 % at dof 3). dof >= 1.
double FQuantile95OneDof(double dof);

}  // namespace slidelab
