#pragma once
// `validate --calibrate`'s profile plot: one panel per parameter, the cost rise over the fit's minimum
// (with the others re-fitted at each point) against the parameter's value, the 95 % threshold and the
// interval's ends, drawn by gnuplot like the overlay plots.

#include <string>
#include <vector>

#include "core/lab/calibration.h"

namespace slidelab::cli {

// Writes `png_path` through a temporary name. Throws std::runtime_error when gnuplot fails.
void PlotProfiles(const std::string& title, const std::vector<CalibrationParameter>& parameters,
                  const std::vector<ParameterProfile>& profiles, double cost_min, const std::string& png_path);

}  // namespace slidelab::cli
