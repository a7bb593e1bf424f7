#include "cli/batch/batch_cases.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>

#include "core/base/error.h"
#include "core/io/records/record_reader.h"
#include "core/io/result_writer.h"
#include "core/io/scenario_loader.h"
#include "core/kernels/kernel_parameters.h"
#include "core/kernels/kmax.h"
#include "core/kernels/modal_kmax.h"
#include "core/motion/stochastic_motion.h"
#include "core/model/summary.h"
#include "engines/api/engine_registry.h"
#include "engines/builtin_engines.h"
#include "engines/native/slammer_flexible_result.h"

namespace slidelab::cli {

namespace {

LoadedRecord LoadRecord(const RecordSource& source) {
  LoadedRecord loaded;
  if (source.stochastic) {
    const StochasticMotion motion =
        GenerateStochasticMotion(ParseStochasticSpec(source.text.substr(std::string("stochastic:").size()), "record '" + source.text + "'"));
    loaded.acceleration = motion.acceleration;
    loaded.dt = motion.dt;
    loaded.units = RecordUnits::kMetersPerSecondSquared;  // generated in m/s^2
  } else {
    RecordSamples samples = ReadRecord(source.path, source.format, source.dt);
    RecordUnits units = source.units.value_or(samples.units.value_or(RecordUnits::kG));
    if (samples.units && source.units && *samples.units != *source.units) {
      throw InputError(source.path + ": column 'units' disagrees with the units the record file states");
    }
    loaded.units = units;
    const double to_si = RecordUnitsToSi(units);
    for (double& value : samples.values) value *= to_si;
    loaded.acceleration = std::move(samples.values);
    loaded.dt = samples.dt;
  }
  loaded.intensity = ComputeIntensity(loaded.acceleration, loaded.dt, kResultsIntensity);
  return loaded;
}

std::string OverridesKey(const std::vector<Override>& overrides) {
  std::string key;
  for (const auto& item : overrides) key += item.path + "=" + item.value + ";";
  return key;
}

std::string Exact(double value) {
  std::ostringstream text;
  text.precision(17);
  text << value;
  return text.str();
}

const Scenario& LoadScenarioOnce(const std::vector<Override>& overrides, BatchContext* context) {
  const auto& entry = context->scenarios.Get(OverridesKey(overrides), [&] {
    return LoadScenarioFromText(context->base_text, context->base_name, context->base_dir, BuiltinScenarioSections(), overrides);
  });
  if (!entry.value) throw InputError(entry.error);
  return *entry.value;
}

// The formulation a row's engine solves, for the native engines a kernel may stand in for.
std::optional<Formulation> NativeFormulation(const std::string& engine) {
  static const std::map<std::string, Formulation> kByEngine = {
      {"newmark", Formulation::kRigid}, {"decoupled", Formulation::kDecoupled}, {"coupled", Formulation::kCoupled}};
  const auto found = kByEngine.find(engine);
  if (found == kByEngine.end()) return std::nullopt;
  return found->second;
}

// The record times the row's factor, in a buffer each thread reuses (a fresh one a case cost
// page faults comparable with a kernel run).
const std::vector<double>& Scaled(const LoadedRecord& record, double factor) {
  thread_local std::vector<double> acceleration;
  acceleration.resize(record.acceleration.size());
  for (std::size_t i = 0; i < acceleration.size(); ++i) acceleration[i] = record.acceleration[i] * factor;
  return acceleration;
}

void RunNewmarkKernel(const RigidBlockParameters& block, const std::vector<double>& acceleration, double dt,
                      ResultRow* row) {
  const RigidBlockSummary summary = SlideRigidBlock(acceleration, dt, block);
  row->permanent_sliding = summary.permanent;
  row->max_sliding = summary.max_abs;
  row->status = "ok";
  row->path = "kernel";
  row->message = summary.came_to_rest ? "newmark kernel" : "newmark kernel; still sliding at the end (gravity beats friction)";
}

void RunModalKernel(const std::vector<double>& acceleration, double dt, const ModalSlidingParameters& parameters,
                    ResultRow* row) {
  const ModalSlidingSummary summary = SlideModalBody(acceleration, dt, parameters);
  const std::string name = parameters.formulation == ModalFormulation::kCoupled ? "coupled kernel" : "decoupled kernel";
  row->permanent_sliding = summary.permanent;
  row->max_sliding = summary.max_abs;
  row->status = "ok";
  row->path = "kernel";
  row->message = summary.ended_sticking ? name : name + "; still sliding at the end of the tail";
}

// ky/kmax of a flexible body, kmax computed once per record, body (the row's overrides) and tail
// by `unit_kmax`: a_eq is linear in the record (gravity only shifts the body statically), so the
// cache holds kmax per unit |scale| and the row's factor multiplies it.
template <typename UnitKmax>
void SetKmax(const BatchCase& batch_case, double factor, BatchContext* context, ResultRow* row, UnitKmax unit_kmax) {
  const std::string key = batch_case.record.cache_key() + "|" + OverridesKey(batch_case.overrides) + "|" + Exact(batch_case.tail);
  const auto& entry = context->unit_kmax.Get(key, unit_kmax);
  if (!entry.value) throw InputError(entry.error);
  const double kmax = *entry.value * std::abs(factor);
  if (kmax > 0.0) row->ky_kmax = row->ky_g * kStandardGravity / kmax;
}

}  // namespace

const char* BuiltInBaseScenario() {
  return "name: batch\n"
         "description: the batch's built-in base, a rigid block on a horizontal plane\n"
         "body: {kind: rigid, base: {mass: 1.0, size: [0.5, 0.5, 0.5]}}\n"
         "interface: {condition: free, sliding: two-way, friction: {static: 0.1, kinetic: 0.1}}\n"
         "excitation: {kind: pulse, amplitude: 0.0, length: 1.0}\n"
         "simulation: {output_dt: 0.005}\n";
}

CaseOutcome RunCase(const BatchCase& batch_case, BatchContext* context) {
  const auto start = std::chrono::steady_clock::now();
  CaseOutcome outcome;
  const std::string where = context->manifest_path + ":" + std::to_string(batch_case.line) + ": id " + batch_case.id;
  ResultRow row;
  row.id = batch_case.id;
  row.record = batch_case.record.text;
  row.engine = batch_case.engine;
  row.polarity = PolarityName(batch_case.polarity);
  try {
    const auto& record_entry = context->records.Get(batch_case.record.cache_key(), [&] {
      return LoadRecord(batch_case.record);
    });
    if (!record_entry.value) throw InputError(record_entry.error);
    const LoadedRecord& record = *record_entry.value;

    // The row's overrides, then its yield: in the base's own terms when it gives
    // interface.yield_acceleration_g, else as friction on the incline the overrides give.
    std::vector<Override> overrides = batch_case.overrides;
    const Scenario* loaded = &LoadScenarioOnce(overrides, context);
    if (batch_case.ky_g) {
      if (loaded->interface.yield_acceleration_g) {
        overrides.push_back({"interface.yield_acceleration_g", Exact(*batch_case.ky_g)});
      } else {
        const double theta = loaded->incline_rad();
        const double mu = (*batch_case.ky_g + std::sin(theta)) / std::cos(theta);
        overrides.push_back({"interface.friction.static", Exact(mu)});
        overrides.push_back({"interface.friction.kinetic", Exact(mu)});
      }
      loaded = &LoadScenarioOnce(overrides, context);
    }
    const double factor = batch_case.scale * PolaritySign(batch_case.polarity, batch_case.engine);
    row.scheme = loaded->simulation.scheme == IntegrationScheme::kSlammer ? "slammer" : "exact";
    row.ky_g = batch_case.ky_g ? *batch_case.ky_g : loaded->rigid_yield_acceleration() / kStandardGravity;
    row.pga_g = record.intensity.pga * std::abs(factor) / kStandardGravity;
    row.pgv = record.intensity.pgv * std::abs(factor);
    row.arias = record.intensity.arias * factor * factor;
    row.d5_95 = record.intensity.d5_95;

    const std::optional<Formulation> formulation = NativeFormulation(batch_case.engine);
    const KernelChoice kernel =
        context->series || !formulation ? KernelChoice{} : ChooseKernel(*loaded, *formulation);
    if (const auto* block = std::get_if<RigidBlockParameters>(&kernel)) {
      RunNewmarkKernel(*block, Scaled(record, factor), record.dt, &row);
    } else if (const auto* modal = std::get_if<ModalSlidingParameters>(&kernel)) {
      ModalSlidingParameters parameters = *modal;
      parameters.tail = batch_case.tail;
      SetKmax(batch_case, factor, context, &row,
              [&] { return PeakModalEquivalentAcceleration(record.acceleration, record.dt, parameters); });
      RunModalKernel(Scaled(record, factor), record.dt, parameters, &row);
    } else {
      // Made shared, so the Result shares it instead of copying the record once more.
      const auto scenario = std::make_shared<Scenario>(*loaded);
      row.path = "engine";
      scenario->name = batch_case.series_name();
      Excitation& excitation = scenario->excitation;
      RecordExcitation& case_record = excitation.motion.emplace<RecordExcitation>();
      case_record.units = record.units;  // the row's (or its file's), never the base scenario's
      case_record.file = batch_case.record.text;
      case_record.path = batch_case.record.path;
      case_record.format = batch_case.record.format;
      case_record.dt = record.dt;
      case_record.scale = factor;
      case_record.duration = 0.0;
      case_record.sample_dt = record.dt;
      case_record.acceleration.resize(record.acceleration.size());
      for (std::size_t i = 0; i < record.acceleration.size(); ++i) {
        case_record.acceleration[i] = record.acceleration[i] * factor;
      }
      excitation.duration = static_cast<double>(record.acceleration.size() - 1) * record.dt;
      excitation.tail = batch_case.tail;
      // ky/kmax for the flexible formulations, from the fixed-base response. kmax is the fixed-base
      // body's, whatever scheme slides it: a modal body's comes from its one mode's closed form as
      // for the kernels' rows (scheme slammer rows paid the engines' equivalent motion, about 20 ms a
      // 9,000-sample record against the summary's 0.2 ms), any other body's from that motion.
      if (scenario->body.kind != BodyKind::kRigid && formulation && *formulation != Formulation::kRigid) {
        Scenario exact_base = *loaded;
        exact_base.simulation.scheme = IntegrationScheme::kExact;
        if (std::optional<ModalSlidingParameters> mode = ModalKernelParameters(exact_base, Formulation::kDecoupled)) {
          mode->tail = batch_case.tail;
          SetKmax(batch_case, factor, context, &row,
                  [&] { return PeakModalEquivalentAcceleration(record.acceleration, record.dt, *mode); });
        } else {
          SetKmax(batch_case, factor, context, &row, [&] { return PeakEquivalentAcceleration(*scenario) / std::abs(factor); });
        }
      }
      try {
        const Engine& engine = EngineRegistry::Global().Get(batch_case.engine);
        // SLAMMER's decoupled and coupled steps summarized without the engine's Result (rows,
        // energies): the same scheme on the same inputs, where the engine would run it.
        if (!context->series && scenario->simulation.scheme == IntegrationScheme::kSlammer && formulation &&
            *formulation != Formulation::kRigid && !engine.CannotRun(*scenario)) {
          const SlammerFlexibleSummary summary = SummarizeSlammerFlexible(batch_case.engine, *scenario);
          const std::string name = "slammer " + batch_case.engine + " kernel";
          row.permanent_sliding = summary.permanent;
          row.max_sliding = summary.max_abs;
          row.status = "ok";
          row.path = "kernel";
          row.message = summary.ended_sticking ? name : name + "; still sliding at the end of the record";
          row.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
          outcome.row = row;
          return outcome;
        }
        const Result result = engine.Run(scenario);
        const Summary summary = Summarize(result);
        row.permanent_sliding = summary.permanent_sliding;
        row.max_sliding = summary.max_abs_sliding;
        row.status = "ok";
        row.message = summary.ended_sticking ? "" : "still sliding at the end of the tail";
        if (context->series) {
          WriteResult(result, summary, (std::filesystem::path(context->out_dir) / "series").string());
        }
      } catch (const UnsupportedError& error) {
        row.status = "skipped";
        row.message = error.what();
      } catch (const RunError& error) {
        row.status = "failed";
        row.message = error.what();
      }
    }
  } catch (const InputError& error) {
    outcome.bad_row = where + ": " + error.what();
    return outcome;
  } catch (const std::exception& error) {
    row.status = "failed";
    row.message = error.what();
  }
  row.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  outcome.row = row;
  return outcome;
}

}  // namespace slidelab::cli
