#include "core/io/scenario_loader.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "core/base/error.h"
#include "core/base/text_file.h"
#include "core/base/text_split.h"
#include "core/io/records/record_numbers.h"
#include "core/io/records/record_reader.h"
#include "core/model/scenario_sections.h"
#include "core/io/yaml_document.h"
#include "core/io/yaml_reader.h"

namespace slidelab {

namespace {

// At most nine digits, so std::stoul cannot overflow (an out_of_range would surface as a failed run).
bool IsIndex(const std::string& part) {
  return !part.empty() && part.size() <= 9 && part.find_first_not_of("0123456789") == std::string::npos;
}

// Removes the key at a dotted path (--unset, --set key=~), which must exist in a mapping: a removal
// that removes nothing is a typo.
void RemoveKey(YAML::Node root, const std::string& path) {
  const auto parts = SplitDottedPath(path);
  YAML::Node node = root;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    YAML::Node next;
    if (node.IsSequence() && IsIndex(parts[i]) && std::stoul(parts[i]) < node.size()) next.reset(node[std::stoul(parts[i])]);
    if (node.IsMap()) next.reset(node[parts[i]]);
    if (!next.IsDefined() || next.IsNull()) {
      throw InputError("--unset " + path + ": the scenario has no " + path + " to remove");
    }
    node.reset(next);
  }
  if (!node.IsMap() || !node[parts.back()].IsDefined()) {
    throw InputError("--unset " + path + ": the scenario has no " + path + " to remove" +
                     (node.IsSequence() ? " (list items cannot be removed)" : ""));
  }
  node.remove(parts.back());
}

// Sets a scalar at a dotted path, creating mappings on the way; list items are addressed by index
// and must exist. The value ~ (YAML's null) removes the key instead.
void ApplyOverride(YAML::Node root, const Override& override_value) {
  if (override_value.value == kRemoveKey) {
    RemoveKey(root, override_value.path);
    return;
  }
  const auto parts = SplitDottedPath(override_value.path);
  YAML::Node node = root;
  std::string walked;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::string& part = parts[i];
    walked += (walked.empty() ? "" : ".") + part;
    const bool last = i + 1 == parts.size();
    if (node.IsSequence()) {
      if (!IsIndex(part) || std::stoul(part) >= node.size()) {
        throw InputError("--set " + override_value.path + ": " + walked + ": the list has " +
                         std::to_string(node.size()) + " items (index from 0)");
      }
      YAML::Node item = node[std::stoul(part)];
      if (last) {
        if (!item.IsScalar() && item.IsDefined() && !item.IsNull()) {
          throw InputError("--set " + override_value.path + ": only a single value can be set (it is a " +
                           std::string(item.IsMap() ? "mapping" : "list") + ")");
        }
        // A fresh node, so a rule it breaks is reported as coming from --set, not from the file.
        node[std::stoul(part)] = YAML::Node(override_value.value);
        return;
      }
      node.reset(item);
      continue;
    }
    if (node.IsDefined() && !node.IsNull() && !node.IsMap()) {
      throw InputError("--set " + override_value.path + ": " + walked + " is below a single value");
    }
    if (last) {
      YAML::Node existing = node[part];
      if (existing.IsDefined() && (existing.IsMap() || existing.IsSequence())) {
        throw InputError("--set " + override_value.path + ": only a single value can be set (it is a " +
                         std::string(existing.IsMap() ? "mapping" : "list") + ")");
      }
      node[part] = YAML::Node(override_value.value);
      return;
    }
    YAML::Node next = node[part];
    if (!next.IsDefined() || next.IsNull()) {
      node[part] = YAML::Node(YAML::NodeType::Map);
      next = node[part];
    }
    node.reset(next);
  }
}

// The sliding mass of a slope as one mode of a uniform shear beam: height, Vs and damping.
void ReadModalBody(MappingReader& body_in, Body* body) {
  body->height = body_in.number("height");
  body_in.require(body->height > 0, "height", "must be > 0 m", body->height);
  body->shear_wave_velocity = body_in.number("shear_wave_velocity");
  body_in.require(body->shear_wave_velocity > 0, "shear_wave_velocity", "must be > 0 m/s", body->shear_wave_velocity);
  body->mass = body_in.number("mass", 1000.0);
  body_in.require(body->mass > 0, "mass", "must be > 0 kg", body->mass);
  MappingReader damping = body_in.child("damping");
  body->damping.kind = DampingKind::kModal;
  body->damping.ratio = damping.number("ratio", 0.0);
  damping.require(body->damping.ratio >= 0 && body->damping.ratio < 1, "ratio", "must be in [0, 1) (fraction of critical)",
                  body->damping.ratio);
  damping.reject_unknown();
  // A base block is optional (it only sizes a drawing); plates, rods and springs are for lumped bodies.
  if (body_in.has("base")) {
    MappingReader base = body_in.child("base");
    const std::vector<double> size = base.numbers("size");
    if (size.size() == 3) body->base.size = {size[0], size[1], size[2]};
    base.reject_unknown();
  }
  for (const char* key : {"plates", "rods", "stiffness", "springs"}) {
    if (body_in.has(key)) body_in.fail(key, "is for body.kind lumped; a modal body has height, shear_wave_velocity and damping", "a value");
  }
  body_in.reject_unknown();
}

void ReadBody(MappingReader body_in, Body* body) {
  body->kind = body_in.choice<BodyKind>(
      "kind", {{"rigid", BodyKind::kRigid}, {"lumped", BodyKind::kLumped}, {"modal", BodyKind::kModal}});
  if (body->kind == BodyKind::kModal) {
    ReadModalBody(body_in, body);
    return;
  }
  MappingReader base = body_in.child("base", true);
  body->base.mass = base.number("mass");
  base.require(body->base.mass > 0, "mass", "must be > 0 kg", body->base.mass);
  const std::vector<double> size = base.numbers("size");
  if (size.size() != 3) base.fail("size", "must be [x, y, z] in m", std::to_string(size.size()) + " values");
  for (int i = 0; i < 3; ++i) {
    base.require_item(size[i] > 0, "size", i, "every side must be > 0 m", size[i]);
    body->base.size[i] = size[i];
  }
  base.reject_unknown();

  auto plates = body_in.children("plates", body->kind == BodyKind::kLumped);
  if (body->kind == BodyKind::kRigid && !plates.empty()) {
    body_in.fail("plates", "is for body.kind lumped; a rigid body has none", std::to_string(plates.size()) + " plates");
  }
  if (body->kind == BodyKind::kLumped && plates.empty()) {
    body_in.fail("plates", "a lumped body needs at least one plate", "an empty list");
  }
  double previous_height = 0.0;
  for (auto& plate_in : plates) {
    Plate plate;
    plate.mass = plate_in.number("mass");
    plate_in.require(plate.mass > 0, "mass", "must be > 0 kg", plate.mass);
    plate.radius = plate_in.number("radius");
    plate_in.require(plate.radius > 0, "radius", "must be > 0 m", plate.radius);
    plate.thickness = plate_in.number("thickness");
    plate_in.require(plate.thickness > 0, "thickness", "must be > 0 m", plate.thickness);
    plate.height = plate_in.number("height");
    plate_in.require(plate.height > previous_height, "height",
                     "must be > 0 m and above the plate below (plates go bottom to top)", plate.height);
    previous_height = plate.height;
    plate_in.reject_unknown();
    body->plates.push_back(plate);
  }

  if (body->kind == BodyKind::kLumped) {
    body->stiffness = body_in.choice<StiffnessModel>(
        "stiffness", {{"cantilever", StiffnessModel::kCantilever}, {"shear", StiffnessModel::kShear}},
        StiffnessModel::kCantilever);
  } else if (body_in.has("stiffness")) {
    body_in.fail("stiffness", "is for body.kind lumped", "'" + body_in.text("stiffness") + "'");
  }
  const bool rods_required = body->kind == BodyKind::kLumped && body->stiffness == StiffnessModel::kCantilever;
  if (body_in.has("rods") || rods_required) {
    MappingReader rods = body_in.child("rods", rods_required);
    body->rods.count = rods.integer("count", 2);
    rods.require(body->rods.count >= 1, "count", "must be >= 1", body->rods.count);
    body->rods.diameter = rods.number("diameter");
    rods.require(body->rods.diameter > 0, "diameter", "must be > 0 m", body->rods.diameter);
    body->rods.youngs_modulus = rods.number("youngs_modulus");
    rods.require(body->rods.youngs_modulus > 0, "youngs_modulus", "must be > 0 Pa", body->rods.youngs_modulus);
    body->rods.spacing = rods.number("spacing", 0.0);
    rods.require(body->rods.spacing >= 0, "spacing", "must be >= 0 m", body->rods.spacing);
    rods.reject_unknown();
  }
  if (body->kind == BodyKind::kLumped && body->stiffness == StiffnessModel::kShear) {
    body->springs = body_in.numbers("springs");
    if (body->springs.size() != body->plates.size()) {
      body_in.fail("springs", "the shear model needs one spring (N/m) per plate, base to top",
                   std::to_string(body->springs.size()) + " for " + std::to_string(body->plates.size()) + " plates");
    }
    for (std::size_t i = 0; i < body->springs.size(); ++i) {
      body_in.require_item(body->springs[i] > 0, "springs", i, "every spring must be > 0 N/m", body->springs[i]);
    }
  } else if (body_in.has("springs")) {
    body_in.fail("springs", "are for body.stiffness shear", "a list");
  }
  if (body_in.has("damping") || body->kind == BodyKind::kLumped) {
    MappingReader damping = body_in.child("damping");
    body->damping.kind = damping.choice<DampingKind>(
        "kind", {{"rayleigh", DampingKind::kRayleigh}, {"modal", DampingKind::kModal}}, DampingKind::kRayleigh);
    body->damping.ratio = damping.number("ratio", 0.0);
    damping.require(body->damping.ratio >= 0, "ratio", "must be >= 0 (fraction of critical)", body->damping.ratio);
    damping.require(body->damping.ratio < 1, "ratio", "must be < 1 (an underdamped body)", body->damping.ratio);
    damping.reject_unknown();
  }
  body_in.reject_unknown();
}

void ReadFriction(MappingReader friction_in, Friction* friction) {
  friction->law = friction_in.choice<FrictionLaw>(
      "law", {{"coulomb", FrictionLaw::kCoulomb}, {"velocity-dependent", FrictionLaw::kVelocityDependent}},
      FrictionLaw::kCoulomb);
  if (friction->law == FrictionLaw::kCoulomb) {
    friction->static_coefficient = friction_in.number("static");
    friction_in.require(friction->static_coefficient >= 0, "static", "must be >= 0", friction->static_coefficient);
    friction->kinetic_coefficient = friction_in.number("kinetic", friction->static_coefficient);
    friction_in.require(friction->kinetic_coefficient >= 0, "kinetic", "must be >= 0", friction->kinetic_coefficient);
    if (friction->kinetic_coefficient > friction->static_coefficient) {
      std::ostringstream rule;
      rule << "must not exceed interface.friction.static (" << friction->static_coefficient << ")";
      friction_in.require(false, "kinetic", rule.str(), friction->kinetic_coefficient);
    }
  } else {
    friction->fast = friction_in.number("fast");
    friction_in.require(friction->fast >= 0, "fast", "must be >= 0", friction->fast);
    friction->slow = friction_in.number("slow");
    friction_in.require(friction->slow >= 0, "slow", "must be >= 0", friction->slow);
    friction->rate = friction_in.number("rate");
    friction_in.require(friction->rate >= 0, "rate", "must be >= 0 s/m", friction->rate);
  }
  friction_in.reject_unknown();
}

void ReadInterface(MappingReader interface_in, Interface* interface) {
  interface->condition = interface_in.choice<InterfaceCondition>(
      "condition", {{"free", InterfaceCondition::kFree}, {"fixed", InterfaceCondition::kFixed}});
  interface->incline_deg = interface_in.number("incline_deg", 0.0);
  interface_in.require(interface->incline_deg >= 0 && interface->incline_deg < 90, "incline_deg",
                       "must be in [0, 90) degrees", interface->incline_deg);
  interface->sliding = interface_in.choice<SlidingDirection>(
      "sliding", {{"two-way", SlidingDirection::kTwoWay}, {"downslope-only", SlidingDirection::kDownslopeOnly}},
      SlidingDirection::kTwoWay);
  if (interface_in.has("yield_acceleration_g")) {
    // ky replaces the friction coefficients: mu = (ky + sin(theta)) / cos(theta), Coulomb, mu_s = mu_k.
    if (interface_in.has("friction")) {
      interface_in.fail("yield_acceleration_g", "replaces interface.friction: give one of them", "both");
    }
    const double ky_g = interface_in.number("yield_acceleration_g");
    interface_in.require(ky_g >= 0, "yield_acceleration_g", "must be >= 0 (in g)", ky_g);
    interface->yield_acceleration_g = ky_g;
    const double theta = interface->incline_deg * 3.14159265358979323846 / 180.0;
    const double mu = (ky_g + std::sin(theta)) / std::cos(theta);
    interface->friction = {FrictionLaw::kCoulomb, mu, mu, 0.0, 0.0, 0.0};
  } else {
    const bool friction_required = interface->condition == InterfaceCondition::kFree;
    if (interface_in.has("friction") || friction_required) {
      ReadFriction(interface_in.child("friction", friction_required), &interface->friction);
    }
  }
  interface_in.reject_unknown();
}

void ReadRecordExcitation(MappingReader& in, const std::string& base_dir, Excitation* excitation) {
  RecordExcitation& record = excitation->motion.emplace<RecordExcitation>();
  record.file = in.text("file");
  std::filesystem::path file(record.file);
  record.path = file.is_absolute() ? record.file : (std::filesystem::path(base_dir) / file).lexically_normal().string();
  record.format = in.choice<RecordFormat>(
      "format", {{"column", RecordFormat::kColumn}, {"time-series", RecordFormat::kTimeSeries}, {"at2", RecordFormat::kAt2},
                 {"csv", RecordFormat::kCsv}, {"knet", RecordFormat::kKnet}, {"cosmos", RecordFormat::kCosmos}},
      RecordFormat::kColumn);
  record.units = in.choice<RecordUnits>(
      "units", {{"g", RecordUnits::kG}, {"m/s2", RecordUnits::kMetersPerSecondSquared}, {"gal", RecordUnits::kGal}},
      RecordUnits::kG);
  const bool units_given = in.has("units");
  record.dt = in.number("dt", 0.0);
  in.require(record.dt >= 0, "dt", "must be > 0 s", record.dt);
  record.scale = in.number("scale", 1.0);
  in.require(record.scale != 0.0, "scale", "must not be 0 (the table would not move)", record.scale);
  record.duration = in.number("duration", 0.0);
  in.require(record.duration >= 0, "duration", "must be > 0 s (0 or absent: the whole record)", record.duration);
  excitation->tail = in.number("tail", 0.0);
  in.require(excitation->tail >= 0, "tail", "must be >= 0 s", excitation->tail);

  RecordSamples samples;
  try {
    samples = ReadRecord(record.path, record.format, record.dt);
  } catch (const InputError& error) {
    // Say which scenario key led to the record.
    throw InputError(std::string(error.what()) + " [" + DescribeLocation(in.file(), in.node()["file"]) + ": " +
                     in.key_path("file") + "]");
  }
  // K-NET and COSMOS files state their units; a units key must then agree with the file.
  if (samples.units) {
    if (units_given && *samples.units != record.units) {
      in.fail("units", "disagrees with the units the record file states; leave units out", "'" + in.text("units") + "'");
    }
    record.units = *samples.units;
  }
  const double to_si = RecordUnitsToSi(record.units);
  std::size_t count = samples.values.size();
  if (record.duration > 0.0) {
    count = std::min(count, static_cast<std::size_t>(std::floor(record.duration / samples.dt + 1e-9)) + 1);
  }
  record.sample_dt = samples.dt;
  record.acceleration.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    record.acceleration[i] = samples.values[i] * to_si * record.scale;
    if (!std::isfinite(record.acceleration[i])) {
      std::ostringstream rule;
      rule << "the value " << samples.values[i] << " times " << to_si << " (units to m/s2) times excitation.scale "
           << record.scale << " is beyond the largest number (overflow) [" << DescribeLocation(in.file(), in.node()["file"])
           << ": " << in.key_path("file") << "]";
      FailRecordAt(record.path, samples.LineOf(i), rule.str());
    }
  }
  excitation->duration = static_cast<double>(count - 1) * samples.dt;
}

void ReadExcitation(MappingReader in, const std::string& base_dir, Excitation* excitation) {
  const ExcitationKind kind = in.choice<ExcitationKind>(
      "kind", {{"sine", ExcitationKind::kSine}, {"pulse", ExcitationKind::kPulse}, {"record", ExcitationKind::kRecord}});
  switch (kind) {
    case ExcitationKind::kSine: {
      SineExcitation& sine = excitation->motion.emplace<SineExcitation>();
      sine.frequency = in.number("frequency");
      in.require(sine.frequency > 0, "frequency", "must be > 0 Hz", sine.frequency);
      sine.amplitude = in.number("amplitude");
      sine.duration = in.number("duration");
      in.require(sine.duration > 0, "duration", "must be > 0 s", sine.duration);
      sine.ramp = in.number("ramp", 0.0);
      in.require(sine.ramp >= 0 && 2 * sine.ramp <= sine.duration, "ramp",
                 "must be >= 0 s and at most half the duration", sine.ramp);
      excitation->duration = sine.duration;
      excitation->tail = in.number("tail", 0.0);
      in.require(excitation->tail >= 0, "tail", "must be >= 0 s", excitation->tail);
      break;
    }
    case ExcitationKind::kPulse: {
      PulseExcitation& pulse = excitation->motion.emplace<PulseExcitation>();
      pulse.shape = in.choice<PulseShape>("shape", {{"rectangular", PulseShape::kRectangular}, {"sine", PulseShape::kSine}},
                                          PulseShape::kRectangular);
      pulse.amplitude = in.number("amplitude");
      pulse.length = in.number("length");
      in.require(pulse.length > 0, "length", "must be > 0 s", pulse.length);
      excitation->duration = in.number("duration", pulse.length);
      in.require(excitation->duration >= pulse.length, "duration", "must be at least the pulse length", excitation->duration);
      break;
    }
    case ExcitationKind::kRecord:
      ReadRecordExcitation(in, base_dir, excitation);
      break;
  }
  in.reject_unknown();
}

void ReadSimulation(MappingReader in, Simulation* simulation) {
  simulation->output_dt = in.number("output_dt", simulation->output_dt);
  in.require(simulation->output_dt > 0, "output_dt", "must be > 0 s", simulation->output_dt);
  simulation->tolerance = in.number("tolerance", simulation->tolerance);
  in.require(simulation->tolerance > 0 && simulation->tolerance < 1, "tolerance", "must be in (0, 1)", simulation->tolerance);
  simulation->scheme = in.choice<IntegrationScheme>(
      "scheme", {{"exact", IntegrationScheme::kExact}, {"slammer", IntegrationScheme::kSlammer}}, IntegrationScheme::kExact);
  in.reject_unknown();
}

// Flattens a registered section into dotted keys and checks each against its spec.
void ReadSection(const SectionSpec& spec, const YAML::Node& node, const std::string& prefix,
                 const std::string& file, OptionMap* out) {
  if (!node.IsMap()) FailAt(file, node, spec.path + prefix, "must be a mapping of keys", "a single value or list");
  for (const auto& entry : node) {
    const std::string key = prefix.empty() ? entry.first.as<std::string>() : prefix.substr(1) + "." + entry.first.as<std::string>();
    const std::string full = spec.path + "." + key;
    if (entry.second.IsMap()) {
      ReadSection(spec, entry.second, "." + key, file, out);
      continue;
    }
    const OptionSpec* option = FindOption(spec, key);
    if (!option) {
      std::vector<std::string> known;
      for (const auto& candidate : spec.options) known.push_back(candidate.key);
      const std::string suggestion = DidYouMean(key, known);
      FailAt(file, entry.first, full,
             "is not a known key here" + (suggestion.empty() ? std::string(" (see docs/scenario.md)") : suggestion), "'" + key + "'");
    }
    if (!entry.second.IsScalar()) FailAt(file, entry.second, full, "must be a single value", "a list");
    const std::string text = entry.second.Scalar();
    if (std::holds_alternative<double>(option->default_value)) {
      YAML::Node holder;
      holder[key] = entry.second;
      MappingReader reader(holder, spec.path + prefix, file);
      // Re-read through MappingReader so numbers are parsed and rejected the same way everywhere.
      double value = 0.0;
      try {
        value = reader.number(key);
      } catch (const InputError&) {
        FailAt(file, entry.second, full, "must be a finite number", "'" + text + "'");
      }
      if ((option->min && value < *option->min) || (option->max && value > *option->max)) {
        std::ostringstream rule;
        rule << "must be in [" << (option->min ? std::to_string(*option->min) : "-inf") << ", "
             << (option->max ? std::to_string(*option->max) : "inf") << "]";
        FailAt(file, entry.second, full, rule.str(), text);
      }
      (*out)[key] = value;
    } else if (std::holds_alternative<bool>(option->default_value)) {
      if (text == "true" || text == "false") (*out)[key] = text == "true";
      else FailAt(file, entry.second, full, "must be true or false", "'" + text + "'");
    } else {
      if (!option->choices.empty() &&
          std::find(option->choices.begin(), option->choices.end(), text) == option->choices.end()) {
        std::string names;
        for (const auto& choice : option->choices) names += (names.empty() ? "" : " | ") + choice;
        FailAt(file, entry.second, full, "must be one of " + names, "'" + text + "'");
      }
      (*out)[key] = text;
    }
  }
}

const std::vector<std::string> kCoreKeys = {"name", "description", "body", "interface", "excitation", "simulation", "limits"};

void ReadLimits(MappingReader in, RunLimits* limits) {
  limits->max_rows = in.number("max_rows", limits->max_rows);
  in.require(limits->max_rows >= 1, "max_rows", "must be >= 1", limits->max_rows);
  limits->max_events = in.number("max_events", limits->max_events);
  in.require(limits->max_events >= 1, "max_events", "must be >= 1", limits->max_events);
  limits->max_steps = in.number("max_steps", limits->max_steps);
  in.require(limits->max_steps >= 1, "max_steps", "must be >= 1", limits->max_steps);
  in.reject_unknown();
}

// The work the scenario asks for, bounded from its inputs before anything runs (run_limits.h): a
// typo (0.001 written 1e-30, 1.4 Hz written 1.4e6) is refused with the numbers, not started to fail
// after minutes or gigabytes; a run that means it raises the limit in `limits:`.
void CheckWork(const YAML::Node& root, const std::string& file, const Scenario& scenario) {
  const double end_time = scenario.excitation.end_time();
  const double rows = end_time / scenario.simulation.output_dt;
  if (!(rows <= scenario.limits.max_rows)) {
    std::string rule = fmt::format("gives {:.3g} rows over the {:g} s of motion and tail (about {:.3g} GB of CSV)", rows,
                                   end_time, rows * 300e-9);
    if (const RecordExcitation* record = scenario.excitation.record()) {
      rule += fmt::format(", the record's {} samples of dt {:g} s lasting {:g} s", record->acceleration.size(), record->sample_dt,
                          scenario.excitation.duration);
    }
    rule += fmt::format("; at most {:g} (limits.max_rows raises it)", scenario.limits.max_rows);
    // The node that gave output_dt, when one did (yaml-cpp's lookup of an absent key is an invalid node).
    const bool given = root["simulation"].IsDefined() && root["simulation"].IsMap() && root["simulation"]["output_dt"].IsDefined();
    if (!given) {
      throw InputError(fmt::format("{}: simulation.output_dt (the default, {:g} s) {}", file, scenario.simulation.output_dt, rule));
    }
    FailAt(file, root["simulation"]["output_dt"], "simulation.output_dt", rule, fmt::format("{:g}", scenario.simulation.output_dt));
  }
  // A sine's events: a pulse is one and a record's are bounded by its samples (run_limits.h).
  if (const auto* sine = std::get_if<SineExcitation>(&scenario.excitation.motion)) {
    const double cycles = sine->frequency * sine->duration;
    const double events = kEventsPerExcitationCycle * cycles;
    if (!(events <= scenario.limits.max_events)) {
      MappingReader excitation(root["excitation"], "excitation", file);
      excitation.require(false, "frequency",
                         fmt::format("gives {:.3g} excitation cycles over {:g} s, up to {:.3g} stick/slip events (about {:.3g} "
                                     "GB of JSON); at most {:g} events (limits.max_events raises it)",
                                     cycles, sine->duration, events, events * 190e-9, scenario.limits.max_events),
                         sine->frequency);
    }
  }
}

// A name for a message: its characters that are not printable ASCII as \xNN (a newline, a NUL).
std::string QuotedName(const std::string& name) {
  std::string shown = "'";
  for (unsigned char c : name.substr(0, 80)) {
    if (c >= 0x20 && c < 0x7f) {
      shown += static_cast<char>(c);
    } else {
      shown += fmt::format("\\x{:02x}", c);
    }
  }
  return shown + (name.size() > 80 ? "...' (" + std::to_string(name.size()) + " characters)" : "'");
}

// Top-level keys other than the core ones are registered sections: "engines" holds one per engine.
// Read before the core sections, so a misspelt `bdoy:` is named as itself, not as a missing body.
void ReadSections(const YAML::Node& root, const std::string& file, const ScenarioSections& registry,
                  Scenario* scenario) {
  for (const auto& entry : root) {
    const std::string key = entry.first.as<std::string>();
    if (std::find(kCoreKeys.begin(), kCoreKeys.end(), key) != kCoreKeys.end()) continue;
    auto read_one = [&](const std::string& path, const YAML::Node& name_node, const YAML::Node& value) {
      const SectionSpec* spec = registry.Find(path);
      if (!spec) {
        std::string known;
        // Suggestions among what can stand at this level: the core keys and the first part of each section.
        std::vector<std::string> candidates;
        const bool engine_section = path.rfind("engines.", 0) == 0;
        if (!engine_section) candidates = kCoreKeys;
        for (const auto& section : registry.all()) {
          known += (known.empty() ? "" : ", ") + section.path;
          const bool of_engine = section.path.rfind("engines.", 0) == 0;
          if (engine_section && of_engine) candidates.push_back(section.path);
          if (!engine_section) candidates.push_back(section.path.substr(0, section.path.find('.')));
        }
        const std::string suggestion = DidYouMean(path, candidates);
        FailAt(file, name_node, path,
               suggestion.empty() ? "is not a known key or section (known sections: " +
                                        (known.empty() ? std::string("none") : known) + ")"
                                  : "is not a known key" + suggestion,
               "'" + path + "'");
      }
      if (value.IsNull()) return;
      ReadSection(*spec, value, "", file, &scenario->sections[path]);
    };
    if (key == "engines" && entry.second.IsMap()) {
      for (const auto& engine : entry.second) read_one("engines." + engine.first.as<std::string>(), engine.first, engine.second);
    } else {
      read_one(key, entry.first, entry.second);
    }
  }
}

}  // namespace

Override ParseOverride(const std::string& text) {
  const std::size_t equals = text.find('=');
  if (equals == std::string::npos || equals == 0 || equals + 1 == text.size()) {
    throw InputError("--set " + text + ": must be key.path=value (list items by index: body.plates.2.mass=4.0)");
  }
  return Override{text.substr(0, equals), text.substr(equals + 1)};
}

Scenario LoadScenarioFromText(const std::string& text, const std::string& source_name, const std::string& base_dir,
                              const ScenarioSections& sections, const std::vector<Override>& overrides) {
  YAML::Node root = LoadYamlDocument(text, source_name);
  if (!root.IsMap()) throw InputError(source_name + ": a scenario must be a mapping of keys (name, body, ...)");
  // Removals first, so `--unset interface.friction --set interface.yield_acceleration_g=0.1` and
  // a new friction law's keys apply to a file that had another law, in whatever order they are given.
  for (const auto& override_value : overrides) {
    if (override_value.value == kRemoveKey) ApplyOverride(root, override_value);
  }
  for (const auto& override_value : overrides) {
    if (override_value.value != kRemoveKey) ApplyOverride(root, override_value);
  }
  if (!overrides.empty()) CheckYamlDocument(root, source_name);  // the values --set gave

  Scenario scenario;
  scenario.source_file = source_name;
  ReadSections(root, source_name, sections, &scenario);
  MappingReader top(root, "", source_name);
  scenario.name = top.text("name", std::filesystem::path(source_name).stem().string());
  if (const std::string rule = NameRuleBroken(scenario.name); !rule.empty()) {
    top.fail("name", rule, QuotedName(scenario.name));
  }
  scenario.description = top.text("description", "");
  ReadBody(top.child("body", true), &scenario.body);
  ReadInterface(top.child("interface", true), &scenario.interface);
  ReadExcitation(top.child("excitation", true), base_dir, &scenario.excitation);
  ReadSimulation(top.child("simulation"), &scenario.simulation);
  ReadLimits(top.child("limits"), &scenario.limits);
  CheckWork(root, source_name, scenario);
  return scenario;
}

Scenario LoadScenario(const std::string& path, const ScenarioSections& sections,
                      const std::vector<Override>& overrides) {
  const std::string text = ReadTextFile(path, "scenario");
  const std::string base_dir = std::filesystem::path(path).parent_path().string();
  return LoadScenarioFromText(text, path, base_dir.empty() ? "." : base_dir, sections, overrides);
}

}  // namespace slidelab
