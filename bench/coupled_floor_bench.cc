// What the coupled reference study cannot do without, each piece timed alone (issue 18's 5 ms): set
// against BM_Engine/coupled_free_study, the pieces show what any exact solver of this study at 1 ms
// rows pays and what is the solver's own organisation. Same body, table and step as the study; no
// switch tests, peaks or energies unless a benchmark says so.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "core/io/scenario_loader.h"
#include "core/model/result.h"
#include "core/model/table_motion.h"
#include "core/solver/linear_response.h"
#include "core/solver/phase_dynamics.h"
#include "core/solver/table_forcing.h"
#include "engines/builtin_engines.h"
#include "engines/native/native_problem.h"

namespace slidelab {
namespace {

constexpr double kStep = 1e-3;     // s, the study's internal step and row interval
constexpr int kStudySteps = 34000;  // 34 s: 32 s of motion and 2 s of rest

// The free study as the solver sets it up; its stick phase's response is PhaseDynamics' own.
struct Study {
  Study()
      : scenario(LoadScenario(std::string(SLIDELAB_SOURCE_DIR) + "/scenarios/botero_romo_free.yaml",
                              BuiltinScenarioSections())),
        problem(NativeProblem(scenario)),
        table(TableMotion::FromExcitation(scenario.excitation)),
        phases(problem, table) {}
  Scenario scenario;
  SlidingProblem problem;
  TableMotion table;
  PhaseDynamics phases;  // reads `table`, so a Study stays where it is made
};

const Study& FreeStudy() {
  static const Study study;
  return study;
}

// Per step: the modal state advanced over the step by the cached coefficients under the table's
// forcing (the stick phase throughout: the phase with the sinusoids), the table sampled at the
// step's end, u, u' and u'' of the plates read out, and a row of the study's channels stored (26
// for three plates; the table's, the base's and the plates' set as the solver sets them, the rest 0).
void BM_CoupledFloor_AdvanceSampleReadRow(benchmark::State& state) {
  const Study& study = FreeStudy();
  const LinearResponse& stick = study.phases.stick_response();
  const double gx = study.problem.gravity_along;
  const int n = stick.size();
  const ChannelLayout layout(n);
  std::vector<double> motion(3 * n), row(layout.count, 0.0);
  for (auto _ : state) {
    Result result = MakeResult("floor", study.scenario);
    RowAppender rows(&result);
    LinearResponse::ComplexVector y = LinearResponse::ComplexVector::Zero(stick.mode_count());
    LinearResponse::StepCoefficients coefficients;
    for (int k = 0; k < kStudySteps; ++k) {
      const double t = k * kStep;
      const StepForcing forcing = TableForcing(study.table, t, -gx);
      if (!coefficients.matches(kStep, forcing)) stick.ComputeCoefficients(kStep, forcing, &coefficients);
      stick.Advance(&y, coefficients, forcing);
      double a, v, u, jerk;
      study.table.EvaluateInto(t + kStep, Side::kRight, &a, &v, &u, &jerk);
      stick.Readout(y, a - gx, motion.data());
      row[layout.time] = t + kStep;
      row[layout.table_acc] = a;
      row[layout.table_vel] = v;
      row[layout.table_disp] = u;
      row[layout.base_acc] = a;  // sticking
      for (int i = 0; i < n; ++i) {
        row[layout.plate_disp(i)] = motion[i];
        row[layout.plate_acc(i)] = a + motion[2 * n + i];
      }
      rows.Append(row.data());
    }
    rows.Flush();
    benchmark::DoNotOptimize(result.columns.data());
  }
  state.counters["ns_per_step"] =
      benchmark::Counter(kStudySteps, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_CoupledFloor_AdvanceSampleReadRow)->Unit(benchmark::kMillisecond);

// Probes as the turns fall: a step's start (s) anywhere in the 32 s of motion and a time into it (s),
// uniform over the step.
std::vector<std::pair<double, double>> ProbeTimes() {
  std::mt19937_64 random(18);
  std::uniform_real_distribution<double> fraction(0.0, 1.0);
  std::vector<std::pair<double, double>> probes(4096);
  for (auto& [start, tau] : probes) {
    start = std::floor(32000.0 * fraction(random)) * kStep;
    tau = fraction(random) * kStep;
  }
  return probes;
}

// One turn probe's propagation as the study needs 9,021 of them (settings.peak_turns) and the
// switch searches about 3,000 more: fresh coefficients for a step of a fraction of 1 ms, the
// advance, and the table at that time.
void BM_CoupledFloor_FreshPropagation(benchmark::State& state) {
  const Study& study = FreeStudy();
  const LinearResponse& stick = study.phases.stick_response();
  const double gx = study.problem.gravity_along;
  const std::vector<std::pair<double, double>> probes = ProbeTimes();
  LinearResponse::ComplexVector y0 = LinearResponse::ComplexVector::Constant(stick.mode_count(), {1e-3, 2e-3});
  LinearResponse::StepCoefficients coefficients;
  std::size_t next = 0;
  for (auto _ : state) {
    const auto [start, tau] = probes[next++ % probes.size()];
    const StepForcing forcing = TableForcing(study.table, start, -gx);
    stick.ComputeCoefficients(tau, forcing, &coefficients);
    LinearResponse::ComplexVector y = y0;
    stick.Advance(&y, coefficients, forcing);
    double a, v, u, jerk;
    study.table.EvaluateInto(start + tau, Side::kRight, &a, &v, &u, &jerk);
    benchmark::DoNotOptimize(y.data());
    benchmark::DoNotOptimize(a);
  }
}
BENCHMARK(BM_CoupledFloor_FreshPropagation)->Unit(benchmark::kNanosecond);

// The table's part of that probe alone: the step's forcing at its start and the table at the
// probe's time (one sine and cosine per sinusoid).
void BM_CoupledFloor_TableAtAProbe(benchmark::State& state) {
  const Study& study = FreeStudy();
  const double gx = study.problem.gravity_along;
  const std::vector<std::pair<double, double>> probes = ProbeTimes();
  std::size_t next = 0;
  for (auto _ : state) {
    const auto [start, tau] = probes[next++ % probes.size()];
    const StepForcing forcing = TableForcing(study.table, start, -gx);
    double a, v, u, jerk;
    study.table.EvaluateInto(start + tau, Side::kRight, &a, &v, &u, &jerk);
    benchmark::DoNotOptimize(forcing);
    benchmark::DoNotOptimize(a);
  }
}
BENCHMARK(BM_CoupledFloor_TableAtAProbe)->Unit(benchmark::kNanosecond);

}  // namespace
}  // namespace slidelab
