// The one-mode sliding kernels (core/kernels/modal_sliding_kernel.h, run by slidelab batch for decoupled
// and coupled on a modal body) against the decoupled and coupled engines, which solve the same
// problem exactly by other means (complex modal propagation, events located on it): real and
// stochastic records, several yields, both polarities, two-way and downslope-only, an incline,
// mu_s > mu_k, and the stiff limit where the period is shorter than the record's step.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/kernels/kernel_parameters.h"
#include "core/kernels/kmax.h"
#include "core/kernels/modal_kmax.h"
#include "core/kernels/modal_sliding_kernel.h"
#include "core/io/records/record_reader.h"
#include "core/kernels/rigid_block_kernel.h"
#include "core/io/scenario_loader.h"
#include "core/motion/stochastic_motion.h"
#include "core/model/summary.h"
#include "engines/api/engine_registry.h"
#include "engines/builtin_engines.h"
#include "tests/support/test_scenarios.h"

namespace slidelab {
namespace {

struct Record {
  std::string name;
  std::vector<double> acceleration;  // m/s^2
  double dt = 0.0;                   // s
};

Record Shared(const std::string& file, double dt) {
  RecordSamples samples = ReadRecord(testing::RecordPath(file), RecordFormat::kColumn, dt);
  for (double& value : samples.values) value *= kStandardGravity;
  return {file, samples.values, dt};
}

const std::vector<Record>& SharedRecords() {
  static const std::vector<Record> records = {Shared("CapeMendocino1992_PET-000", 0.02),
                                              Shared("LomaPrieta1989_LGP-000", 0.005),
                                              Shared("Northridge1994_RRS-228", 0.01)};
  return records;
}

Record Stochastic(std::uint64_t seed, double pga_g) {
  StochasticMotionParameters p;
  p.seed = seed;
  p.pga_g = pga_g;
  p.duration = 15.0;
  return {"stochastic seed " + std::to_string(seed), GenerateStochasticMotion(p).acceleration, p.dt};
}

struct Slope {
  double height = 20.0;   // m
  double vs = 300.0;      // m/s
  double damping = 0.05;
  double incline_deg = 0.0;
  std::string sliding = "two-way";
  double mu_static = 0.1, mu_kinetic = 0.1;
  double tail = 2.0;      // s
  double polarity = 1.0;
};

// The scenario a batch case runs: the base with the record as its excitation (cli/batch/batch_cases.cc).
Scenario SlopeScenario(const Slope& slope, const Record& record) {
  const std::string text =
      "name: slope\nbody: {kind: modal, height: " + std::to_string(slope.height) +
      ", shear_wave_velocity: " + std::to_string(slope.vs) + ", damping: {ratio: " + std::to_string(slope.damping) +
      "}}\ninterface: {condition: free, incline_deg: " + std::to_string(slope.incline_deg) + ", sliding: " +
      slope.sliding + ", friction: {static: " + std::to_string(slope.mu_static) + ", kinetic: " +
      std::to_string(slope.mu_kinetic) + "}}\nexcitation: {kind: pulse, amplitude: 0.0, length: 1.0}\n"
      "simulation: {output_dt: " + std::to_string(record.dt) + "}\n";
  Scenario scenario = LoadScenarioFromText(text, "slope.yaml", ".", BuiltinScenarioSections());
  Excitation& excitation = scenario.excitation;
  RecordExcitation& case_record = excitation.motion.emplace<RecordExcitation>();
  case_record.format = RecordFormat::kColumn;
  case_record.dt = record.dt;
  case_record.sample_dt = record.dt;
  case_record.scale = slope.polarity;
  case_record.acceleration = record.acceleration;
  for (double& value : case_record.acceleration) value *= slope.polarity;
  excitation.duration = static_cast<double>(record.acceleration.size() - 1) * record.dt;
  excitation.tail = slope.tail;
  return scenario;
}

// The formulation the engine of that name solves (the batch's own mapping, cli/batch/batch_cases.cc).
Formulation FormulationOf(const std::string& engine) {
  return engine == "coupled" ? Formulation::kCoupled : engine == "decoupled" ? Formulation::kDecoupled : Formulation::kRigid;
}

double MuForYield(double ky_g, double incline_deg) {
  const double theta = incline_deg * std::numbers::pi / 180.0;
  return (ky_g + std::sin(theta)) / std::cos(theta);
}

struct Agreement {
  double permanent_error = 0.0;  // m
  double max_error = 0.0;        // m, kernel - engine (the engine samples at output_dt)
  int cases = 0, max_exact = 0;
  int stops_seen = 0;            // stops checked against the engine's rows
};

// Runs the kernel and the engine on one scenario and checks them against each other.
void ExpectAgreement(const Scenario& scenario, const std::string& engine, Agreement* agreement) {
  const auto parameters = ModalKernelParameters(scenario, FormulationOf(engine));
  ASSERT_TRUE(parameters);
  ModalSlidingTrace trace;
  const RecordExcitation& record = *scenario.excitation.record();
  const ModalSlidingSummary kernel = SlideModalBody(record.acceleration, record.sample_dt, *parameters, &trace);
  const Result result = EngineRegistry::Global().Get(engine).Run(scenario);
  const Summary summary = Summarize(result);
  // Two exact solutions: they differ by rounding and by where each locates a switch inside its
  // 1e-12 s bracket, a sliding of order 1e-12 s x 1 m/s per switch; 1e-9 m leaves room for a few
  // hundred switches.
  EXPECT_NEAR(kernel.permanent, summary.permanent_sliding, 1e-9) << engine;
  EXPECT_EQ(kernel.ended_sticking, summary.ended_sticking) << engine;
  // The same switches, each within the event tolerance's neighbourhood (1e-9 s: 1e-12 s brackets,
  // shifted by the rounding of the state they are located on).
  ASSERT_EQ(trace.times.size(), result.events.size()) << engine;
  for (std::size_t i = 0; i < trace.times.size(); ++i) {
    const Event& event = result.events[i];
    const int kind = event.kind == EventKind::kSlipStart ? event.direction : 0;
    ASSERT_EQ(trace.kinds[i], kind) << engine << " switch " << i << " at " << event.time << " s";
    ASSERT_NEAR(trace.times[i], event.time, 1e-9) << engine << " switch " << i;
  }
  // The sliding between switches: while it sticks after a stop, the engine's rows hold s at that
  // stop; every stop whose stick spans a row is checked there (1e-9 m, as the permanent sliding).
  const auto& time = result.column("time");
  const auto& sliding = result.column("sliding_disp");
  double unseen_peak = 0.0;  // max |s| at stops no row sees (a reversal within one output step)
  for (std::size_t i = 0; i < trace.times.size(); ++i) {
    if (trace.kinds[i] != 0) continue;
    const double next = i + 1 < trace.times.size() ? trace.times[i + 1] : INFINITY;
    const auto row = std::upper_bound(time.begin(), time.end(), trace.times[i] + 1e-9);
    if (row != time.end() && *row < next - 1e-9) {
      EXPECT_NEAR(sliding[row - time.begin()], trace.sliding[i], 1e-9) << engine << " stop at " << trace.times[i] << " s";
      ++agreement->stops_seen;
    } else {
      unseen_peak = std::max(unseen_peak, std::abs(trace.sliding[i]));
    }
  }
  // max |s|: the kernel's is exact (at the stops), and so is the engine's (its stops are kept
  // between rows, issue #13); adding the stops no row sees changes nothing.
  EXPECT_NEAR(kernel.max_abs, std::max(summary.max_abs_sliding, unseen_peak), 1e-9) << engine;
  EXPECT_NEAR(kernel.max_abs, summary.max_abs_sliding, 1e-9) << engine;
  const double difference = kernel.max_abs - summary.max_abs_sliding;
  agreement->permanent_error = std::max(agreement->permanent_error, std::abs(kernel.permanent - summary.permanent_sliding));
  agreement->max_error = std::max(agreement->max_error, difference);
  ++agreement->cases;
  if (std::abs(difference) <= 1e-9) ++agreement->max_exact;
}

void Report(const Agreement& agreement, const std::string& what) {
  std::printf("%s: %d cases, permanent within %.2e m, %d stops checked against rows, max |s| equal to the "
              "engine's rows in %d (else above them by up to %.2e m, at stops no row sees)\n",
              what.c_str(), agreement.cases, agreement.permanent_error, agreement.stops_seen, agreement.max_exact,
              agreement.max_error);
}

TEST(ModalSlidingKernel, AgreesWithTheEnginesOnTheSharedRecords) {
  Agreement agreement;
  for (const Record& record : SharedRecords()) {
    for (double ky : {0.05, 0.15}) {
      for (const char* sliding : {"two-way", "downslope-only"}) {
        for (double polarity : {1.0, -1.0}) {
          Slope slope;
          slope.sliding = sliding;
          slope.polarity = polarity;
          slope.mu_static = slope.mu_kinetic = MuForYield(ky, 0.0);
          SCOPED_TRACE(record.name + " ky " + std::to_string(ky) + " " + sliding + " polarity " + std::to_string(polarity));
          for (const char* engine : {"decoupled", "coupled"}) ExpectAgreement(SlopeScenario(slope, record), engine, &agreement);
        }
      }
    }
  }
  Report(agreement, "bundled records");
}

TEST(ModalSlidingKernel, AgreesWithTheEnginesOnStochasticRecords) {
  Agreement agreement;
  for (std::uint64_t seed : {11u, 12u, 13u}) {
    const Record record = Stochastic(seed, 0.4);
    for (double ky : {0.08, 0.2}) {
      for (const char* sliding : {"two-way", "downslope-only"}) {
        Slope slope;
        slope.sliding = sliding;
        slope.vs = seed == 13u ? 150.0 : 300.0;  // T = 0.53 s and 0.27 s
        slope.mu_static = slope.mu_kinetic = MuForYield(ky, 0.0);
        SCOPED_TRACE(record.name + " ky " + std::to_string(ky) + " " + sliding);
        for (const char* engine : {"decoupled", "coupled"}) ExpectAgreement(SlopeScenario(slope, record), engine, &agreement);
      }
    }
  }
  Report(agreement, "stochastic records");
}

TEST(ModalSlidingKernel, AgreesWithTheEnginesOnAnInclineAndWithStaticAboveKinetic) {
  Agreement agreement;
  for (const Record& record : SharedRecords()) {
    for (const char* sliding : {"two-way", "downslope-only"}) {
      Slope slope;
      slope.incline_deg = 12.0;  // gravity along the plane, the mode's static deflection under it
      slope.sliding = sliding;
      slope.mu_static = slope.mu_kinetic = MuForYield(0.1, slope.incline_deg);
      SCOPED_TRACE(record.name + " incline " + sliding);
      for (const char* engine : {"decoupled", "coupled"}) ExpectAgreement(SlopeScenario(slope, record), engine, &agreement);
      Slope rubbing;
      rubbing.sliding = sliding;
      rubbing.mu_static = 0.2;
      rubbing.mu_kinetic = 0.14;
      SCOPED_TRACE(record.name + " mu_s > mu_k " + sliding);
      for (const char* engine : {"decoupled", "coupled"}) ExpectAgreement(SlopeScenario(rubbing, record), engine, &agreement);
    }
  }
  Report(agreement, "incline and mu_s > mu_k");
}

TEST(ModalSlidingKernel, AgreesWithTheEnginesWhenThePeriodIsShorterThanTheStep) {
  // Vs 40 km/s: T = 2 ms against Northridge's 10 ms samples, five oscillations per sample.
  Agreement agreement;
  const Record& record = SharedRecords()[2];
  Slope slope;
  slope.vs = 40000.0;
  slope.mu_static = slope.mu_kinetic = MuForYield(0.1, 0.0);
  for (const char* engine : {"decoupled", "coupled"}) ExpectAgreement(SlopeScenario(slope, record), engine, &agreement);
  Report(agreement, "stiff");
}

TEST(ModalSlidingKernel, TendsToTheNewmarkKernelAsTheSlopeStiffens) {
  const Record& record = SharedRecords()[1];  // Loma Prieta, dt 5 ms
  RigidBlockParameters block;
  block.static_limit = block.kinetic_limit = 0.1 * kStandardGravity;
  const double rigid = SlideRigidBlock(record.acceleration, record.dt, block).permanent;
  ASSERT_GT(std::abs(rigid), 0.05);
  for (const char* engine : {"decoupled", "coupled"}) {
    double previous = INFINITY;
    for (double vs : {3e3, 3e4, 3e5}) {  // T = 27 ms, 2.7 ms, 0.27 ms
      Slope slope;
      slope.vs = vs;
      slope.mu_static = slope.mu_kinetic = MuForYield(0.1, 0.0);
      const Scenario scenario = SlopeScenario(slope, record);
      const auto parameters = ModalKernelParameters(scenario, FormulationOf(engine));
      ASSERT_TRUE(parameters);
      const double flexible = SlideModalBody(record.acceleration, record.dt, *parameters).permanent;
      const double gap = std::abs(flexible - rigid);
      // The body's flexibility acts as (T / T_motion)^2: tenfold stiffer, about a hundredfold closer.
      EXPECT_LT(gap, previous / 10.0) << engine << " Vs " << vs;
      previous = gap;
    }
    // At T = 0.27 ms against motions of periods above 0.05 s: (T / T_motion)^2 < 1e-4.
    EXPECT_LT(previous, 1e-4 * std::abs(rigid)) << engine;
  }
}

TEST(ModalSlidingKernel, KmaxIsTheFixedBaseEquivalentAccelerationsPeak) {
  std::vector<Record> records = SharedRecords();
  records.push_back(Stochastic(21, 0.3));
  for (const Record& record : records) {
    for (double incline : {0.0, 12.0}) {
      Slope slope;
      slope.incline_deg = incline;
      slope.mu_static = slope.mu_kinetic = MuForYield(0.1, incline);
      const Scenario scenario = SlopeScenario(slope, record);
      const auto parameters = ModalKernelParameters(scenario, Formulation::kDecoupled);
      ASSERT_TRUE(parameters);
      const double kernel = PeakModalEquivalentAcceleration(record.acceleration, record.dt, *parameters);
      const double engine = PeakEquivalentAcceleration(scenario);
      // The same grid (dt / 4) on two exact propagations of the same mode: rounding only.
      EXPECT_NEAR(kernel, engine, 1e-10 * engine) << record.name << " incline " << incline;
      // A flexible body's kmax is not the PGA (T = 0.27 s amplifies these records).
      double pga = 0.0;
      for (double a : record.acceleration) pga = std::max(pga, std::abs(a));
      EXPECT_GT(std::abs(kernel - pga), 0.05 * pga) << record.name;
    }
  }
}

TEST(ModalSlidingKernel, RunsOnlyWhatItSolves) {
  const Record& record = SharedRecords()[0];
  Slope slope;
  Scenario scenario = SlopeScenario(slope, record);
  EXPECT_TRUE(ModalKernelParameters(scenario, Formulation::kCoupled));
  EXPECT_FALSE(ModalKernelParameters(scenario, Formulation::kRigid));
  Scenario fixed = scenario;
  fixed.interface.condition = InterfaceCondition::kFixed;
  EXPECT_FALSE(ModalKernelParameters(fixed, Formulation::kCoupled));
  Scenario velocity = scenario;
  velocity.interface.friction.law = FrictionLaw::kVelocityDependent;
  EXPECT_FALSE(ModalKernelParameters(velocity, Formulation::kDecoupled));
  Scenario slammer = scenario;
  slammer.simulation.scheme = IntegrationScheme::kSlammer;
  EXPECT_FALSE(ModalKernelParameters(slammer, Formulation::kDecoupled));
  // zeta 0.5: the fixed-base mode is underdamped, the slip mode (zeta / sqrt(kappa) = 1.15) is not.
  Scenario heavy = scenario;
  heavy.body.damping.ratio = 0.5;
  EXPECT_TRUE(ModalKernelParameters(heavy, Formulation::kDecoupled));
  EXPECT_FALSE(ModalKernelParameters(heavy, Formulation::kCoupled));
  EXPECT_TRUE(std::holds_alternative<std::monostate>(ChooseKernel(heavy, Formulation::kCoupled)));
}

TEST(KernelChoice, TheRigidBlockTakesTheFrictionPerUnitMassOnTheIncline) {
  Slope slope;
  slope.incline_deg = 30.0;
  slope.sliding = "downslope-only";
  slope.mu_static = 0.8;
  slope.mu_kinetic = 0.7;
  const Scenario scenario = SlopeScenario(slope, SharedRecords()[0]);
  const KernelChoice choice = ChooseKernel(scenario, Formulation::kRigid);
  ASSERT_TRUE(std::holds_alternative<RigidBlockParameters>(choice));
  const RigidBlockParameters& block = std::get<RigidBlockParameters>(choice);
  // cos 30 deg = sqrt(3) / 2, sin 30 deg = 1 / 2, by hand; 1e-12 m/s^2 is rounding on ~7 m/s^2.
  EXPECT_NEAR(block.static_limit, 0.8 * kStandardGravity * std::sqrt(3.0) / 2.0, 1e-12);
  EXPECT_NEAR(block.kinetic_limit, 0.7 * kStandardGravity * std::sqrt(3.0) / 2.0, 1e-12);
  EXPECT_NEAR(block.gravity_along, kStandardGravity / 2.0, 1e-12);
  EXPECT_TRUE(block.downslope_only);
  // The one-mode kernels take the same numbers.
  const KernelChoice modal = ChooseKernel(scenario, Formulation::kDecoupled);
  ASSERT_TRUE(std::holds_alternative<ModalSlidingParameters>(modal));
  EXPECT_EQ(std::get<ModalSlidingParameters>(modal).static_limit, block.static_limit);
  EXPECT_EQ(std::get<ModalSlidingParameters>(modal).kinetic_limit, block.kinetic_limit);
  EXPECT_EQ(std::get<ModalSlidingParameters>(modal).formulation, ModalFormulation::kDecoupled);
  Scenario fixed = scenario;
  fixed.interface.condition = InterfaceCondition::kFixed;
  EXPECT_TRUE(std::holds_alternative<std::monostate>(ChooseKernel(fixed, Formulation::kRigid)));
}

}  // namespace
}  // namespace slidelab
