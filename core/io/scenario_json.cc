#include "core/io/scenario_json.h"

#include <filesystem>

#include "core/base/text_split.h"

namespace slidelab {

namespace {

using Json = nlohmann::ordered_json;

Json Options(const OptionMap& options) {
  Json out = Json::object();
  for (const auto& [key, value] : options) {
    // Dotted keys become nested mappings again.
    const std::vector<std::string> parts = SplitDottedPath(key);
    Json* node = &out;
    for (std::size_t i = 0; i + 1 < parts.size(); ++i) node = &(*node)[parts[i]];
    std::visit([&](const auto& v) { (*node)[parts.back()] = v; }, value);
  }
  return out;
}

Json BodyJson(const Body& body) {
  Json b;
  if (body.kind == BodyKind::kModal) {
    b["kind"] = "modal";
    b["mass"] = body.mass;
    b["height"] = body.height;
    b["shear_wave_velocity"] = body.shear_wave_velocity;
    b["damping"] = {{"ratio", body.damping.ratio}};
    return b;
  }
  b["kind"] = body.kind == BodyKind::kRigid ? "rigid" : "lumped";
  b["base"] = {{"mass", body.base.mass}, {"size", {body.base.size[0], body.base.size[1], body.base.size[2]}}};
  if (body.kind == BodyKind::kLumped) {
    Json plates = Json::array();
    for (const auto& plate : body.plates) {
      plates.push_back({{"mass", plate.mass}, {"radius", plate.radius}, {"thickness", plate.thickness}, {"height", plate.height}});
    }
    b["plates"] = plates;
    b["stiffness"] = body.stiffness == StiffnessModel::kCantilever ? "cantilever" : "shear";
    if (body.stiffness == StiffnessModel::kShear) b["springs"] = body.springs;
    b["damping"] = {{"kind", body.damping.kind == DampingKind::kRayleigh ? "rayleigh" : "modal"}, {"ratio", body.damping.ratio}};
  }
  if (body.rods.count > 0 && body.rods.diameter > 0) {
    b["rods"] = {{"count", body.rods.count}, {"diameter", body.rods.diameter},
                 {"youngs_modulus", body.rods.youngs_modulus}, {"spacing", body.rods.spacing}};
  }
  return b;
}

}  // namespace

Json ScenarioToJson(const Scenario& scenario) {
  Json j;
  j["name"] = scenario.name;
  j["description"] = scenario.description;
  j["body"] = BodyJson(scenario.body);

  const Interface& in = scenario.interface;
  Json i;
  i["condition"] = in.condition == InterfaceCondition::kFree ? "free" : "fixed";
  i["incline_deg"] = in.incline_deg;
  i["sliding"] = in.sliding == SlidingDirection::kTwoWay ? "two-way" : "downslope-only";
  if (in.friction.law == FrictionLaw::kCoulomb) {
    i["friction"] = {{"law", "coulomb"}, {"static", in.friction.static_coefficient}, {"kinetic", in.friction.kinetic_coefficient}};
  } else {
    i["friction"] = {{"law", "velocity-dependent"}, {"fast", in.friction.fast}, {"slow", in.friction.slow}, {"rate", in.friction.rate}};
  }
  j["interface"] = i;

  const Excitation& ex = scenario.excitation;
  Json e;
  switch (ex.kind()) {
    case ExcitationKind::kSine: {
      const SineExcitation& sine = std::get<SineExcitation>(ex.motion);
      e = {{"kind", "sine"}, {"frequency", sine.frequency}, {"amplitude", sine.amplitude},
           {"duration", sine.duration}, {"ramp", sine.ramp}, {"tail", ex.tail}};
      break;
    }
    case ExcitationKind::kPulse: {
      const PulseExcitation& pulse = std::get<PulseExcitation>(ex.motion);
      e = {{"kind", "pulse"}, {"shape", pulse.shape == PulseShape::kRectangular ? "rectangular" : "sine"},
           {"amplitude", pulse.amplitude}, {"length", pulse.length}, {"duration", ex.duration}};
      break;
    }
    case ExcitationKind::kRecord: {
      const RecordExcitation& record = *ex.record();
      const char* formats[] = {"column", "at2", "csv", "knet", "cosmos", "time-series"};
      // A generated record (a batch's stochastic:...) has no path: its spec is its name.
      const std::string file = record.path.empty() ? record.file
                                                   : std::filesystem::absolute(record.path).lexically_normal().string();
      e = {{"kind", "record"}, {"file", file},
           {"format", formats[static_cast<int>(record.format)]},
           {"units", record.units == RecordUnits::kG ? "g" : record.units == RecordUnits::kGal ? "gal" : "m/s2"}};
      if (record.format == RecordFormat::kColumn) e["dt"] = record.sample_dt;
      e["scale"] = record.scale;
      if (record.duration > 0) e["duration"] = record.duration;
      e["tail"] = ex.tail;
      break;
    }
  }
  j["excitation"] = e;
  j["simulation"] = {{"output_dt", scenario.simulation.output_dt}, {"tolerance", scenario.simulation.tolerance},
                     {"scheme", scenario.simulation.scheme == IntegrationScheme::kExact ? "exact" : "slammer"}};
  Json engines = Json::object();
  for (const auto& [path, options] : scenario.sections) {
    if (path.rfind("engines.", 0) == 0) engines[path.substr(8)] = Options(options);
    else j[path] = Options(options);
  }
  if (!engines.empty()) j["engines"] = engines;
  // Only when raised, so the echo (and scenario_hash) of a scenario within the defaults is as before.
  const RunLimits defaults;
  if (scenario.limits.max_rows != defaults.max_rows || scenario.limits.max_events != defaults.max_events ||
      scenario.limits.max_steps != defaults.max_steps) {
    j["limits"] = {{"max_rows", scenario.limits.max_rows}, {"max_events", scenario.limits.max_events},
                   {"max_steps", scenario.limits.max_steps}};
  }
  return j;
}

}  // namespace slidelab
