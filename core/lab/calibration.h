#pragma once
// Calibration of numeric scenario values against lab recordings (docs/lab-data.md): each value is a
// scenario key path set the way --set sets it (the scenario file is reloaded with overrides, so every
// loader rule still applies), the model is driven by each recording's processed table motion; a
// global stage (a Latin hypercube over the bounds, the lags held at their model-free estimates) picks
// the best few starts, and a bounded robust Levenberg-Marquardt (levenberg_marquardt.h) polishes each,
// the lags fitted with the parameters, over the chosen channels of all recordings together. With mu_s
// and mu_k both fitted, the search moves mu_k and the excess mu_s - mu_k >= 0 (mu_s = mu_k is the
// physical constraint, a legitimate fit, not a bound). Profiles give the intervals (their threshold
// widened for correlated residuals and the drive's noise) and restart the polish when they find a
// lower cost.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/lab/lab_processing.h"
#include "core/lab/levenberg_marquardt.h"
#include "core/model/result.h"
#include "core/io/scenario_loader.h"

namespace slidelab {

struct CalibrationParameter {
  std::string path;     // scenario key path, e.g. interface.friction.static
  double initial = 0.0;
  double lower = 0.0;   // bounds
  double upper = 0.0;
};

// The recordings' response lags (one per recording: its sensors share a logger) are fitted with the
// parameters, because a lag estimated once with the starting values is biased by their error.

// Parses "path[=LOW:HIGH],path..." against the scenario's values (ScenarioToJson). Without bounds a
// value v != 0 may range over v +- 50 % (the global stage searches the whole box); a zero value needs
// bounds. Throws InputError
// for a path that is not a number in the scenario, bad bounds, or a start outside them.
std::vector<CalibrationParameter> ParseCalibrationParameters(const std::string& list, const Scenario& scenario);

// One recording and the scenario that models it.
struct CalibrationTarget {
  std::string scenario_text;    // the scenario file's text
  std::string scenario_source;  // its path, for messages
  std::string base_dir;         // its folder (records resolve against it)
  ScenarioSections sections;    // the extension sections its text may hold (the loader's)
  std::vector<Override> overrides;   // the command's --set, applied first
  const ProcessedRecording* processed = nullptr;
  std::vector<std::string> channels;  // the measured channels fitted
  double lag = 0.0;      // s, start value of the recording's response lag, fitted with the parameters
  std::string lag_method;  // how `lag` was found (stick intervals, or the correlation with the run)
  bool lag_model_free = false;  // found in stick intervals: the fit refines it within kStickLagRefinement
  std::string lag_window;  // where
  double max_lag = 0.5;  // s, bound of |lag|
};

// The scenario of `target` with the parameters set to `values` (its own excitation, not the drive).
// Throws InputError when a loader rule refuses the values.
Scenario ScenarioWithValues(const CalibrationTarget& target, const std::vector<CalibrationParameter>& parameters,
                            const std::vector<double>& values);

// Per fitted channel, the residual of the computed channel, delayed by its recording's lag (`lags`, s,
// one per target; the run's output is 5 times finer than the recording for this), against the
// measured one, divided by rms(measured) sqrt(rows): its sum of squares is the channel's NRMSE^2. False when the scenario refuses the values or the run fails.
using RunEngine = std::function<Result(const Scenario&)>;
bool CalibrationResiduals(const std::vector<CalibrationTarget>& targets, const std::vector<CalibrationParameter>& parameters,
                          const std::vector<double>& values, const std::vector<double>& lags, const RunEngine& run,
                          Eigen::VectorXd* residuals, std::vector<std::vector<double>>* nrmse = nullptr);

// s: how far the fit may move a lag found in stick intervals (under a third of a 200 Hz sample). That
// estimate is off by up to 0.9 ms when mu_s = mu_k (the test set's cases; 0.1 ms otherwise), and a
// lag free to move much further absorbs the model's error again.
inline constexpr double kStickLagRefinement = 1.5e-3;

struct CalibrationOptions {
  LmOptions lm;
  int design_points = 0;      // the global stage's Latin hypercube; 0: 8 per parameter, at least 16
  int polish_starts = 2;      // the best design points (with the start) polished by LM
  std::uint32_t seed = 20261218;  // the design's
  unsigned threads = 0;       // model runs in parallel; 0: every core
  double noise_factor = 2.0;  // a channel is explained when its residual RMS <= this times its noise level
  bool profile = true;        // profile every parameter (the confidence intervals)
};

// A parameter's profile: the cost with the parameter held at each value and the others (and the
// lags) re-fitted.
struct ParameterProfile {
  std::vector<double> values, costs;  // ascending values; costs: sum of NRMSE^2
  double threshold = 0.0;  // the cost rise that bounds the 95 % interval: F(1, dof_eff) (tau s^2 + the drive noise's part)
  double drive_noise_share = 0.0;  // the drive noise's part of the threshold
  double lower = 0.0, upper = 0.0;    // the interval; a bound when the profile does not rise that much
  bool lower_open = false, upper_open = false;  // the profile stays below the threshold down to / up to the bound
  bool identifiable() const { return !lower_open && !upper_open; }
};

// Per fitted channel at the fit: the residual's RMS against the noise level a perfect model would
// leave: the channel's own white noise and the response to the drive's noise (the table
// accelerometer's noise goes through the model).
struct ChannelFit {
  double noise = 0.0;         // SI unit: EstimateWhiteNoise of the measured channel
  double drive_noise = 0.0;   // SI unit: RMS change of the fitted model's channel under a fresh drive noise
  double expected = 0.0;      // SI unit: hypot(noise, drive_noise)
  double residual_rms = 0.0;  // SI unit: rms(computed - measured)
  double residual_robust_rms = 0.0;  // SI unit: 1.4826 median |computed - measured|
  bool explained = false;     // residual_robust_rms <= noise_factor * expected
  double autocorrelation_time = 1.0;  // rows: the residual's integrated autocorrelation time (residual_correlation.h)
};

struct CalibrationResult {
  std::vector<double> fitted;
  std::vector<double> standard_error;  // in the parameters' units, from the Jacobian at the solution
  std::vector<double> lags, lag_standard_error;  // s, per target: each recording's response lag, fitted
  LmResult fit;
  std::vector<std::vector<double>> nrmse_before, nrmse_after;  // per target, per fitted channel
  std::vector<Scenario> calibrated;  // per target, the scenario with the fitted values
  double wall_time_s = 0.0;          // s
  // The global stage.
  int design_points = 0, design_admissible = 0;  // points tried, points the scenario accepted
  std::vector<std::vector<double>> polish_starts;  // the parameters each LM started from
  std::vector<double> polish_costs;                // their final costs (sum of NRMSE^2)
  int evaluations = 0;                             // model runs in all (each a run per recording)
  int evaluations_design = 0, evaluations_polish = 0;  // of `evaluations`: the global stage's, the first polish's
  int restarts = 0;  // polishes restarted from a profile point of lower cost than the fit
  // The verdict.
  std::vector<std::vector<ChannelFit>> channel_fit;  // per target, per fitted channel
  std::vector<ParameterProfile> profiles;            // per parameter (empty without options.profile)
  Eigen::MatrixXd correlation;                       // of the parameters, from the covariance at the fit
  std::vector<bool> on_bound;                        // per parameter: within 1e-6 of the range of a search bound
  std::vector<bool> at_constraint;  // per parameter: mu_s and mu_k when the fit has mu_s = mu_k (not a bound)
  double autocorrelation_time = 1.0;  // rows: the residuals' pooled one, which widens the profile threshold
  bool explains_data = false;                        // every channel explained
  std::string verdict;  // "converged", "not converged", "not identifiable", "on a bound"
  std::string verdict_reason;
  bool converged() const { return verdict == "converged"; }
};

CalibrationResult Calibrate(const std::vector<CalibrationTarget>& targets, const std::vector<CalibrationParameter>& parameters,
                            const RunEngine& run, const CalibrationOptions& options = {});

}  // namespace slidelab
