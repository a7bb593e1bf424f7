#include "core/lab/calibration.h"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <numeric>
#include <random>
#include <sstream>
#include <thread>

#include "core/base/error.h"
#include "core/base/parallel_for.h"
#include "core/base/text_split.h"
#include "core/io/scenario_json.h"
#include "core/lab/calibration_profile.h"
#include "core/lab/residual_correlation.h"
#include "core/lab/response_lag.h"
#include "core/lab/space_filling.h"
#include "core/lab/validation_metrics.h"

namespace slidelab {

namespace {

const nlohmann::ordered_json* Find(const nlohmann::ordered_json& root, const std::string& path) {
  const nlohmann::ordered_json* node = &root;
  for (const std::string& part : SplitDottedPath(path)) {
    if (node->is_object() && node->contains(part)) {
      node = &(*node)[part];
    } else if (node->is_array() && !part.empty() && part.find_first_not_of("0123456789") == std::string::npos &&
               std::stoul(part) < node->size()) {
      node = &(*node)[std::stoul(part)];
    } else {
      return nullptr;
    }
  }
  return node;
}

double ParseNumber(const std::string& text, const std::string& what) {
  std::size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || text.empty() || !std::isfinite(value)) {
    throw InputError("--calibrate " + what + ": '" + text + "' is not a finite number");
  }
  return value;
}

}  // namespace

std::vector<CalibrationParameter> ParseCalibrationParameters(const std::string& list, const Scenario& scenario) {
  const nlohmann::ordered_json json = ScenarioToJson(scenario);
  std::vector<CalibrationParameter> parameters;
  std::stringstream in(list);
  std::string item;
  while (std::getline(in, item, ',')) {
    CalibrationParameter p;
    const std::size_t equals = item.find('=');
    p.path = item.substr(0, equals);
    for (const auto& other : parameters) {
      if (other.path == p.path) throw InputError("--calibrate " + p.path + ": named twice");
    }
    const nlohmann::ordered_json* node = Find(json, p.path);
    if (!node || !node->is_number()) {
      throw InputError("--calibrate " + p.path + ": not a numeric key of scenario " + scenario.source_file +
                       " (a key path as for --set, e.g. interface.friction.static, body.plates.0.mass)");
    }
    p.initial = node->get<double>();
    if (equals != std::string::npos) {
      const std::string bounds = item.substr(equals + 1);
      const std::size_t colon = bounds.find(':');
      if (colon == std::string::npos) throw InputError("--calibrate " + item + ": bounds must be LOW:HIGH");
      p.lower = ParseNumber(bounds.substr(0, colon), item);
      p.upper = ParseNumber(bounds.substr(colon + 1), item);
    } else if (p.initial != 0.0) {
      // +-50 %: a box the global stage can cover with a few dozen runs (give wider bounds for a worse guess).
      p.lower = std::min(p.initial * 0.5, p.initial * 1.5);
      p.upper = std::max(p.initial * 0.5, p.initial * 1.5);
    } else {
      throw InputError("--calibrate " + p.path + ": its value is 0, so give bounds: " + p.path + "=LOW:HIGH");
    }
    if (!(p.lower < p.upper) || p.initial < p.lower || p.initial > p.upper) {
      throw InputError(fmt::format("--calibrate {}: bounds [{}, {}] must be increasing and hold the scenario's value {}",
                                   p.path, p.lower, p.upper, p.initial));
    }
    parameters.push_back(p);
  }
  if (parameters.empty()) throw InputError("--calibrate needs at least one scenario key path");
  return parameters;
}

Scenario ScenarioWithValues(const CalibrationTarget& target, const std::vector<CalibrationParameter>& parameters,
                            const std::vector<double>& values) {
  std::vector<Override> overrides = target.overrides;
  for (std::size_t i = 0; i < parameters.size(); ++i) overrides.push_back({parameters[i].path, fmt::format("{:.17g}", values[i])});
  return LoadScenarioFromText(target.scenario_text, target.scenario_source, target.base_dir, target.sections, overrides);
}

bool CalibrationResiduals(const std::vector<CalibrationTarget>& targets, const std::vector<CalibrationParameter>& parameters,
                          const std::vector<double>& values, const std::vector<double>& lags, const RunEngine& run,
                          Eigen::VectorXd* residuals, std::vector<std::vector<double>>* nrmse) {
  std::vector<double> out;
  if (nrmse) nrmse->clear();
  for (std::size_t t = 0; t < targets.size(); ++t) {
    const CalibrationTarget& target = targets[t];
    Result result;
    try {
      Scenario driven = DriveWithRecording(ScenarioWithValues(target, parameters, values), *target.processed);
      // Output 5 times finer than the recording, so that the lag's interpolation of the exact solution
      // between rows stays smooth enough for the finite-difference Jacobian.
      driven.simulation.output_dt = target.processed->recording->dt / 5.0;
      driven.simulation.channels_only = true;  // the fit reads the rows' channels, no peaks or energies
      result = run(driven);
    } catch (const InputError&) {
      return false;  // a loader rule refuses these values (e.g. mu_k > mu_s)
    } catch (const RunError&) {
      return false;
    }
    const double dt = target.processed->recording->dt;
    std::vector<double> target_nrmse;
    for (std::size_t c = 0; c < target.channels.size(); ++c) {
      const LabChannel& channel = *target.processed->find(target.channels[c]);
      const std::vector<double>& measured = channel.values;
      const std::vector<double> computed = ChannelOnRecordingTimes(result, channel.name, dt, measured.size(), lags[t]);
      double sum2 = 0.0;
      for (double v : measured) sum2 += v * v;
      const double norm = std::sqrt(std::max(sum2, 1e-300));  // rms(measured) sqrt(rows)
      double e2 = 0.0;
      for (std::size_t i = 0; i < measured.size(); ++i) {
        const double e = (computed[i] - measured[i]) / norm;
        out.push_back(e);
        e2 += e * e;
      }
      target_nrmse.push_back(std::sqrt(e2));
    }
    if (nrmse) nrmse->push_back(target_nrmse);
  }
  *residuals = Eigen::Map<Eigen::VectorXd>(out.data(), static_cast<Eigen::Index>(out.size()));
  return true;
}

namespace {

// Seeded draws of a fresh drive noise (below): enough for the noise level and a variance of the
// parameters (a chi-square of 8 degrees of freedom: the variance within a factor 2 at 90 %).
constexpr int kDriveNoiseDraws = 8;

// Per target and fitted channel, the RMS change of the fitted model's channel when its drive gets a
// fresh white noise of the table channel's level (seeded draws): the part of the residual a perfect
// model still has, because the measured drive carries the table accelerometer's noise. `draws`
// receives each draw's change in the residuals' layout and scale (CalibrationResiduals).
std::vector<std::vector<double>> DriveNoiseResponse(const std::vector<CalibrationTarget>& targets,
                                                    const std::vector<CalibrationParameter>& parameters,
                                                    const std::vector<double>& values, const std::vector<double>& lags,
                                                    const RunEngine& run, std::uint32_t seed, unsigned threads,
                                                    std::vector<std::vector<double>>* draws) {
  std::vector<std::vector<double>> out;
  std::mt19937 random(seed);
  std::normal_distribution<double> unit(0.0, 1.0);
  constexpr int kDraws = kDriveNoiseDraws;
  draws->assign(kDraws, {});
  for (std::size_t t = 0; t < targets.size(); ++t) {
    const CalibrationTarget& target = targets[t];
    const ProcessedRecording& processed = *target.processed;
    const double dt = processed.recording->dt;
    const int window = static_cast<int>(std::lround(0.5 / dt));
    const double sigma = EstimateWhiteNoise(processed.recording->channel("table_acc").values, window);
    const Scenario scenario = ScenarioWithValues(target, parameters, values);
    Scenario channels = scenario;
    channels.simulation.channels_only = true;  // the rows' channels are all this reads
    // The drives drawn in order (the seed fixes them), then the clean run and the shaken ones in parallel.
    std::vector<ProcessedRecording> noisy(kDraws, processed);
    for (ProcessedRecording& drive : noisy) {
      for (double& a : drive.table_acc) a += sigma * unit(random);
    }
    std::vector<Result> runs(kDraws + 1);
    std::vector<std::exception_ptr> failures(kDraws + 1);
    ParallelFor(kDraws + 1, threads, [&](int i) {
      try {
        runs[i] = run(DriveWithRecording(channels, i == 0 ? processed : noisy[i - 1]));
      } catch (...) {
        failures[i] = std::current_exception();
      }
    });
    for (const std::exception_ptr& failure : failures) {
      if (failure) std::rethrow_exception(failure);
    }
    const Result& clean = runs[0];
    std::vector<double> sum2(target.channels.size(), 0.0);
    std::size_t rows = processed.recording->time.size();
    // Per channel (the clean run's channel and the measured norm once), then per draw: each draw's
    // vector still holds the channels in order, as the residuals do.
    for (std::size_t c = 0; c < target.channels.size(); ++c) {
      const auto a = ChannelOnRecordingTimes(clean, target.channels[c], dt, rows, lags[t]);
      double measured2 = 0.0;
      for (double v : processed.find(target.channels[c])->values) measured2 += v * v;
      const double norm = std::sqrt(std::max(measured2, 1e-300));
      for (int draw = 0; draw < kDraws; ++draw) {
        const auto b = ChannelOnRecordingTimes(runs[draw + 1], target.channels[c], dt, rows, lags[t]);
        for (std::size_t i = 0; i < rows; ++i) {
          sum2[c] += (a[i] - b[i]) * (a[i] - b[i]);
          (*draws)[draw].push_back((b[i] - a[i]) / norm);
        }
      }
    }
    std::vector<double> rms;
    for (double v : sum2) rms.push_back(std::sqrt(v / static_cast<double>(kDraws * rows)));
    out.push_back(rms);
  }
  return out;
}

// Per parameter, the part of the profile threshold the drive's noise adds: the model is driven by the
// measured table channel, whose noise moves the fit as well as the residuals (errors in the input).
// Linearized at the fit: each draw's change of the model's channels under a fresh drive noise, dr,
// moves the parameters by -(J^T J)^+ J^T dr; their mean square over the draws, var_k, is a cost rise
// of var_k / [(J^T J)^+]_kk along the profile. J by forward differences (backward at a bound or a
// refused point), in parallel.
std::vector<double> DriveNoiseCostRise(const LeastSquaresProblem& natural, const Eigen::VectorXd& optimum,
                                       const Eigen::VectorXd& r, const std::vector<std::vector<double>>& draws,
                                       Eigen::Index n, unsigned threads) {
  std::vector<double> rise(static_cast<std::size_t>(n), 0.0);
  if (draws.empty()) return rise;
  const Eigen::Index m = optimum.size();
  Eigen::MatrixXd jacobian = Eigen::MatrixXd::Zero(r.size(), m);
  ParallelFor(static_cast<int>(m), threads, [&](int j) {
    const double h = 1e-4 * natural.scale[j];
    for (double sign : {1.0, -1.0}) {
      Eigen::VectorXd q = optimum, rq;
      q[j] += sign * h;
      if (q[j] < natural.lower[j] || q[j] > natural.upper[j] || !natural.residuals(q, &rq) || rq.size() != r.size()) continue;
      jacobian.col(j) = (rq - r) / (sign * h);
      break;
    }
  });
  const Eigen::MatrixXd inverse = (jacobian.transpose() * jacobian).completeOrthogonalDecomposition().pseudoInverse();
  Eigen::VectorXd mean_square = Eigen::VectorXd::Zero(m);
  int used = 0;
  for (const auto& draw : draws) {
    if (static_cast<Eigen::Index>(draw.size()) != r.size()) continue;
    const Eigen::Map<const Eigen::VectorXd> dr(draw.data(), r.size());
    const Eigen::VectorXd shift = inverse * (jacobian.transpose() * dr);
    mean_square += shift.cwiseAbs2();
    ++used;
  }
  if (used == 0) return rise;
  mean_square /= used;
  for (Eigen::Index k = 0; k < n; ++k) {
    if (inverse(k, k) > 0.0) rise[k] = mean_square[k] / inverse(k, k);
  }
  return rise;
}

// When mu_s and mu_k are both fitted, the optimizer searches mu_k and the excess mu_s - mu_k >= 0:
// the loader's rule mu_k <= mu_s becomes a plain bound of the search (a fit at mu_s = mu_k, where
// the truth may lie, is then reached by a projected step instead of being refused from one side).
struct FrictionExcess {
  Eigen::Index static_index = -1, kinetic_index = -1;
  bool used() const { return static_index >= 0 && kinetic_index >= 0; }
  Eigen::VectorXd ToNatural(Eigen::VectorXd x) const {
    if (used()) x[static_index] += x[kinetic_index];
    return x;
  }
  Eigen::VectorXd ToSearch(Eigen::VectorXd v) const {
    if (used()) v[static_index] -= v[kinetic_index];
    return v;
  }
  // A C A^T with A the identity plus A(static, kinetic) = 1: the covariance of the parameters.
  Eigen::MatrixXd CovarianceToNatural(const Eigen::MatrixXd& c) const {
    if (!used() || c.rows() == 0) return c;
    Eigen::MatrixXd a = Eigen::MatrixXd::Identity(c.rows(), c.cols());
    a(static_index, kinetic_index) = 1.0;
    return a * c * a.transpose();
  }
};

FrictionExcess FindFrictionExcess(const std::vector<CalibrationParameter>& parameters) {
  FrictionExcess excess;
  for (std::size_t j = 0; j < parameters.size(); ++j) {
    if (parameters[j].path == "interface.friction.static") excess.static_index = static_cast<Eigen::Index>(j);
    if (parameters[j].path == "interface.friction.kinetic") excess.kinetic_index = static_cast<Eigen::Index>(j);
  }
  return excess;
}

}  // namespace

CalibrationResult Calibrate(const std::vector<CalibrationTarget>& targets, const std::vector<CalibrationParameter>& parameters,
                            const RunEngine& run, const CalibrationOptions& options) {
  const auto started = std::chrono::steady_clock::now();
  // The unknowns: the parameters, then one lag per recording. `natural` is the problem in the
  // parameters themselves (the profiles use it); `problem` the one the optimizer searches, where mu_s
  // is replaced by its excess over mu_k when both are fitted (FrictionExcess).
  const auto n = static_cast<Eigen::Index>(parameters.size());
  const auto m = n + static_cast<Eigen::Index>(targets.size());
  const FrictionExcess excess = FindFrictionExcess(parameters);
  LeastSquaresProblem natural;
  natural.lower.resize(m);
  natural.upper.resize(m);
  natural.scale.resize(m);
  Eigen::VectorXd start(m);
  for (Eigen::Index j = 0; j < n; ++j) {
    const CalibrationParameter& p = parameters[j];
    natural.lower[j] = p.lower;
    natural.upper[j] = p.upper;
    natural.scale[j] = p.initial != 0.0 ? std::abs(p.initial) : (p.upper - p.lower) / 10.0;
    start[j] = p.initial;
  }
  for (std::size_t t = 0; t < targets.size(); ++t) {
    const Eigen::Index j = n + static_cast<Eigen::Index>(t);
    natural.lower[j] = -targets[t].max_lag;
    natural.upper[j] = targets[t].max_lag;
    natural.scale[j] = targets[t].processed->recording->dt;
    start[j] = std::clamp(targets[t].lag, -targets[t].max_lag, targets[t].max_lag);
    if (targets[t].lag_model_free) {
      natural.lower[j] = std::max(natural.lower[j], start[j] - kStickLagRefinement);
      natural.upper[j] = std::min(natural.upper[j], start[j] + kStickLagRefinement);
    }
  }
  auto split = [n](const Eigen::VectorXd& x, std::vector<double>* values, std::vector<double>* lags) {
    values->assign(x.data(), x.data() + n);
    lags->assign(x.data() + n, x.data() + x.size());
  };
  std::atomic<int> evaluations{0};
  natural.residuals = [&](const Eigen::VectorXd& x, Eigen::VectorXd* r) {
    ++evaluations;
    std::vector<double> values, lags;
    split(x, &values, &lags);
    return CalibrationResiduals(targets, parameters, values, lags, run, r);
  };
  LeastSquaresProblem problem = natural;
  if (excess.used()) {
    const Eigen::Index s = excess.static_index, k = excess.kinetic_index;
    problem.lower[s] = 0.0;  // the physical constraint mu_k <= mu_s, not a search bound
    problem.upper[s] = natural.upper[s] - natural.lower[k];
    problem.scale[s] = std::max(start[s] - start[k], 0.1 * natural.scale[s]);
    problem.residuals = [&, s](const Eigen::VectorXd& x, Eigen::VectorXd* r) {
      const Eigen::VectorXd v = excess.ToNatural(x);
      if (v[s] < natural.lower[s] || v[s] > natural.upper[s]) return false;  // mu_s outside its own bounds
      return natural.residuals(v, r);
    };
  }
  CalibrationResult result;
  Eigen::VectorXd r;
  std::vector<double> values, lags;
  split(start, &values, &lags);
  if (!CalibrationResiduals(targets, parameters, values, lags, run, &r, &result.nrmse_before)) {
    throw InputError("calibration: the scenario cannot be run with its own values");
  }
  const double start_cost = r.squaredNorm();

  // Global stage: a Latin hypercube over the parameters' bounds, the lags held at their estimates
  // (found where the model is not in question, so a poor trial does not pull them).
  const int points = options.design_points > 0 ? options.design_points : std::max<int>(16, 8 * static_cast<int>(n));
  const auto design = LatinHypercube(points, static_cast<int>(n), options.seed);
  const Eigen::VectorXd search_start = excess.ToSearch(start);
  std::vector<Eigen::VectorXd> trials(points, search_start);
  std::vector<double> costs(points, INFINITY);
  for (int i = 0; i < points; ++i) {
    for (Eigen::Index j = 0; j < n; ++j) trials[i][j] = problem.lower[j] + design[i][j] * (problem.upper[j] - problem.lower[j]);
  }
  ParallelFor(points, options.threads, [&](int i) {
    Eigen::VectorXd ri;
    if (problem.residuals(trials[i], &ri)) costs[i] = ri.squaredNorm();
  });
  result.design_points = points;
  result.evaluations_design = evaluations;
  result.design_admissible = static_cast<int>(std::count_if(costs.begin(), costs.end(), [](double c) { return std::isfinite(c); }));
  trials.push_back(search_start);
  costs.push_back(start_cost);
  std::vector<int> order(trials.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return costs[a] < costs[b]; });
  std::vector<Eigen::VectorXd> starts;
  for (int i : order) {
    if (!std::isfinite(costs[i]) || static_cast<int>(starts.size()) >= std::max(1, options.polish_starts)) break;
    starts.push_back(trials[i]);
  }

  // Local polish: LM from each, the lags fitted with the parameters; the lowest cost wins.
  // The cores the starts leave idle share each LM's Jacobian (the restart below runs alone).
  const unsigned cores = options.threads > 0 ? options.threads : std::max(1u, std::thread::hardware_concurrency());
  LmOptions polish_options = options.lm;
  polish_options.jacobian_threads = std::max<unsigned>(1, cores / std::max<std::size_t>(1, starts.size()));
  LmOptions alone_options = options.lm;
  alone_options.jacobian_threads = cores;
  std::vector<LmResult> fits(starts.size());
  ParallelFor(static_cast<int>(starts.size()), options.threads,
              [&](int i) { fits[i] = MinimizeRobustLeastSquares(problem, starts[i], polish_options); });
  std::size_t best = 0;
  for (std::size_t i = 0; i < fits.size(); ++i) {
    const Eigen::VectorXd from = excess.ToNatural(starts[i]);
    result.polish_starts.emplace_back(from.data(), from.data() + n);
    result.polish_costs.push_back(fits[i].cost_final);
    if (fits[i].cost_final < fits[best].cost_final) best = i;
  }
  result.evaluations_polish = evaluations - result.evaluations_design;
  result.fit = fits[best];
  result.fit.cost_initial = start_cost;  // "before": at the scenario's values
  // The analysis of the fit; a profile that finds a lower cost than the fit's (the others re-fitted
  // from a point the polish did not start from) restarts the polish from there, at most kRestarts times.
  constexpr int kRestarts = 2;
  for (int round = 0;; ++round) {
    std::vector<ProfileSide> sides_found;  // both sides of each parameter's profile, when profiled
    result.calibrated.clear();
    result.channel_fit.clear();
    result.on_bound.clear();
    result.profiles.clear();
    // Back to the parameters themselves: the solution and its covariance (mu_s = excess + mu_k is linear).
    const Eigen::VectorXd optimum = excess.ToNatural(result.fit.p);
    result.fit.p = optimum;
    result.fit.covariance = excess.CovarianceToNatural(result.fit.covariance);
    result.fit.standard_error = result.fit.covariance.diagonal().cwiseMax(0.0).cwiseSqrt();
    split(optimum, &result.fitted, &result.lags);
    const std::vector<double> errors(result.fit.standard_error.data(), result.fit.standard_error.data() + m);
    result.standard_error.assign(errors.begin(), errors.begin() + n);
    result.lag_standard_error.assign(errors.begin() + n, errors.end());
    CalibrationResiduals(targets, parameters, result.fitted, result.lags, run, &r, &result.nrmse_after);
    for (const auto& target : targets) result.calibrated.push_back(ScenarioWithValues(target, parameters, result.fitted));

    // Does the fit explain the data to the noise level? Each channel's residual RMS against its noise.
    result.explains_data = true;
    std::vector<std::vector<double>> drive_noise, drive_draws;
    try {
      drive_noise = DriveNoiseResponse(targets, parameters, result.fitted, result.lags, run, options.seed, options.threads,
                                       &drive_draws);
    } catch (const std::exception&) {
      drive_noise.assign(targets.size(), std::vector<double>());
      drive_draws.clear();
    }
    std::size_t offset = 0;  // into r, the residuals at the fit: per target, per channel, per row
    double tau_weighted = 0.0;  // sum over channels of (sum of squared residuals) times tau
    for (std::size_t t = 0; t < targets.size(); ++t) {
      std::vector<ChannelFit> fits_t;
      for (std::size_t c = 0; c < targets[t].channels.size(); ++c) {
        const LabChannel& channel = *targets[t].processed->find(targets[t].channels[c]);
        double sum2 = 0.0;
        for (double v : channel.values) sum2 += v * v;
        ChannelFit f;
        f.noise = EstimateWhiteNoise(channel.values, static_cast<int>(std::lround(0.5 / targets[t].processed->recording->dt)));
        f.drive_noise = c < drive_noise[t].size() ? drive_noise[t][c] : INFINITY;
        f.expected = std::hypot(f.noise, f.drive_noise);
        const std::size_t rows = channel.values.size();
        f.residual_rms = result.nrmse_after[t][c] * std::sqrt(sum2 / static_cast<double>(rows));
        // The residual's robust RMS (1.4826 MAD about zero): the few samples at a stick-slip jump, where a
        // timing within a sample gives a residual of the jump's size, do not decide it.
        std::vector<double> magnitude(rows);
        for (std::size_t i = 0; i < rows; ++i) magnitude[i] = std::abs(r[static_cast<Eigen::Index>(offset + i)]) * std::sqrt(sum2);
        const std::vector<double> channel_r(r.data() + offset, r.data() + offset + rows);
        f.autocorrelation_time = IntegratedAutocorrelationTime(channel_r);
        tau_weighted += f.autocorrelation_time * r.segment(static_cast<Eigen::Index>(offset), static_cast<Eigen::Index>(rows)).squaredNorm();
        offset += rows;
        std::nth_element(magnitude.begin(), magnitude.begin() + static_cast<long>(rows / 2), magnitude.end());
        f.residual_robust_rms = 1.4826 * magnitude[rows / 2];
        f.explained = f.residual_robust_rms <= options.noise_factor * f.expected;
        result.explains_data = result.explains_data && f.explained;
        fits_t.push_back(f);
      }
      result.channel_fit.push_back(fits_t);
    }

    // Correlations of the parameters, from the covariance at the fit.
    const Eigen::MatrixXd& cov = result.fit.covariance;
    result.correlation = Eigen::MatrixXd::Zero(n, n);
    for (Eigen::Index i = 0; i < n; ++i) {
      for (Eigen::Index j = 0; j < n; ++j) {
        const double d = std::sqrt(cov(i, i) * cov(j, j));
        result.correlation(i, j) = d > 0 ? cov(i, j) / d : (i == j ? 1.0 : 0.0);
      }
    }
    for (Eigen::Index j = 0; j < n; ++j) {
      const double tolerance = 1e-6 * (natural.upper[j] - natural.lower[j]);
      result.on_bound.push_back(result.fitted[j] <= natural.lower[j] + tolerance || result.fitted[j] >= natural.upper[j] - tolerance);
    }

    // Profiles: the 95 % interval of one parameter where the cost rises by F(1, rows / tau - unknowns)
    // tau s^2: s^2 the residual variance at the fit over (rows - unknowns), tau the residuals'
    // integrated autocorrelation time (pooled over the channels, weighted by their squared residuals):
    // correlated rows carry less information than independent ones (residual_correlation.h).
    const double rows_total = static_cast<double>(r.size());
    result.autocorrelation_time = r.squaredNorm() > 0.0 ? std::max(1.0, tau_weighted / r.squaredNorm()) : 1.0;
    if (options.profile) {
      const double dof = std::max<double>(1.0, rows_total - static_cast<double>(m));
      const double dof_effective = std::max<double>(1.0, rows_total / result.autocorrelation_time - static_cast<double>(m));
      const double residual_part = result.autocorrelation_time * result.fit.cost_final / dof;
      const std::vector<double> drive_part = DriveNoiseCostRise(natural, optimum, r, drive_draws, n, options.threads);
      std::vector<double> thresholds(n);
      for (Eigen::Index k = 0; k < n; ++k) thresholds[k] = FQuantile95OneDof(dof_effective) * (residual_part + drive_part[k]);
      LmOptions profile_options = options.lm;
      profile_options.max_iterations = 8;  // warm-started next to the previous point: a few steps do
      profile_options.cost_tolerance = 1e-5;
      std::vector<ProfileSide>& sides = sides_found;
      sides.assign(2 * n, ProfileSide{});
      ParallelFor(static_cast<int>(2 * n), options.threads, [&](int i) {
        const Eigen::Index k = i / 2;
        const double first = std::max(2.0 * std::sqrt(result.autocorrelation_time) * result.standard_error[k], 1e-3 * natural.scale[k]);
        sides[i] = ProfileOneSide(natural, result.fit.p, result.fit.cost_final, k, i % 2 ? 1 : -1, first, thresholds[k],
                                  profile_options);
      });
      for (Eigen::Index k = 0; k < n; ++k) {
        const ProfileSide& down = sides[2 * k];
        const ProfileSide& up = sides[2 * k + 1];
        ParameterProfile profile;
        profile.threshold = thresholds[k];
        profile.drive_noise_share = thresholds[k] > 0.0 ? FQuantile95OneDof(dof_effective) * drive_part[k] / thresholds[k] : 0.0;
        for (std::size_t i = down.values.size(); i-- > 0;) {
          profile.values.push_back(down.values[i]);
          profile.costs.push_back(down.costs[i]);
        }
        profile.values.push_back(result.fitted[k]);
        profile.costs.push_back(result.fit.cost_final);
        profile.values.insert(profile.values.end(), up.values.begin(), up.values.end());
        profile.costs.insert(profile.costs.end(), up.costs.begin(), up.costs.end());
        profile.lower = down.end;
        profile.upper = up.end;
        profile.lower_open = down.open;
        profile.upper_open = up.open;
        result.profiles.push_back(profile);
      }
    }
    double lowest = result.fit.cost_final;
    Eigen::VectorXd better;
    for (const ProfileSide& side : sides_found) {
      if (side.best_cost < lowest) lowest = side.best_cost, better = side.best;
    }
    if (round >= kRestarts || better.size() == 0 || !(lowest < (1.0 - 1e-3) * result.fit.cost_final)) break;
    LmResult again = MinimizeRobustLeastSquares(problem, excess.ToSearch(better), alone_options);
    if (!(again.cost_final < result.fit.cost_final)) break;
    again.cost_initial = start_cost;
    result.fit = again;
    ++result.restarts;
  }

  // mu_s = mu_k: the fit on the physical constraint, a legitimate answer (no jump of the friction at a
  // slip's start), not a search bound; the report says so.
  result.at_constraint.assign(parameters.size(), false);
  if (excess.used()) {
    const Eigen::Index s = excess.static_index, k = excess.kinetic_index;
    if (result.fitted[s] - result.fitted[k] <= 1e-6 * (natural.upper[s] - natural.lower[k])) {
      result.at_constraint[s] = result.at_constraint[k] = true;
    }
  }
  std::string constraint_note;
  if (excess.used() && result.at_constraint[excess.static_index]) {
    constraint_note = "; mu_s = mu_k: the fit is on the physical constraint mu_k <= mu_s (a legitimate answer, not a search bound)";
  }

  // The verdict, the first that applies.
  std::string unidentified, bounded;
  for (Eigen::Index k = 0; k < n; ++k) {
    if (result.on_bound[k]) {
      bounded += (bounded.empty() ? "" : ", ") + parameters[k].path;
    } else if (!result.profiles.empty() && !result.profiles[k].identifiable()) {
      unidentified += (unidentified.empty() ? "" : ", ") + parameters[k].path;
    }
  }
  if (!unidentified.empty()) {
    result.verdict = "not identifiable";
    result.verdict_reason = unidentified + ": the cost's profile stays within its 95 % threshold out to a bound, so "
                            "these channels do not determine it";
  } else if (!bounded.empty()) {
    result.verdict = "on a bound";
    result.verdict_reason = bounded + ": the fit ends on a bound; widen it (path=LOW:HIGH) or check the model";
  } else if (!result.fit.converged) {
    result.verdict = "not converged";
    result.verdict_reason = "the optimizer stopped because " + result.fit.stop_reason;
  } else if (!result.explains_data) {
    result.verdict = "not converged";
    result.verdict_reason = fmt::format("a channel's robust residual RMS exceeds {:g} times its noise level: the fit does "
                                        "not explain the data", options.noise_factor);
  } else {
    result.verdict = "converged";
    result.verdict_reason = fmt::format("the optimizer's test passed ({}) and every channel's robust residual RMS is within {:g} "
                                        "times its noise level", result.fit.stop_reason, options.noise_factor);
  }
  result.verdict_reason += constraint_note;
  result.evaluations = evaluations;
  result.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return result;
}

}  // namespace slidelab
