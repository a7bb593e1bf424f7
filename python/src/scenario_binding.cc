// Scenarios from Python: loaded from a file or from text (a dict as JSON), with the command's
// overrides and messages; their resolved JSON, their modes, and a record given as an array.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>
#include <filesystem>
#include <sstream>

#include "bindings.h"
#include "cli/common/commands.h"
#include "cli/inspect/modes_report.h"
#include "core/base/error.h"
#include "core/io/records/record_reader.h"
#include "core/io/scenario_json.h"
#include "engines/builtin_engines.h"

namespace slidelab::python {

namespace {

// The --unset and --set lists as the command reads them (cli::ScenarioOverrides), so a malformed one
// gets the command's message.
std::vector<Override> Overrides(const std::vector<std::string>& removals, const std::vector<std::string>& values) {
  cli::ScenarioOptions options;
  options.removals = removals;
  options.overrides = values;
  return cli::ScenarioOverrides(options);
}

PyScenario Load(const std::string& path, const std::vector<std::string>& removals, const std::vector<std::string>& values) {
  PyScenario loaded;
  loaded.scenario = std::make_shared<const Scenario>(LoadScenario(path, BuiltinScenarioSections(), Overrides(removals, values)));
  loaded.path = path;
  loaded.removals = removals;
  loaded.values = values;
  return loaded;
}

PyScenario FromText(const std::string& text, const std::string& source_name, const std::string& base_dir) {
  PyScenario loaded;
  loaded.scenario = std::make_shared<const Scenario>(LoadScenarioFromText(text, source_name, base_dir, BuiltinScenarioSections()));
  return loaded;
}

std::string Number(double value) {
  std::ostringstream text;
  text.precision(17);
  text << value;
  return text.str();
}

RecordUnits ParseUnits(const std::string& where, const std::string& units) {
  if (units == "g") return RecordUnits::kG;
  if (units == "m/s2") return RecordUnits::kMetersPerSecondSquared;
  if (units == "gal") return RecordUnits::kGal;
  throw InputError(where + ": excitation.units: must be one of g | m/s2 | gal (got '" + units + "')");
}

// The scenario with its excitation replaced by `acceleration` (in `units`, one sample every dt s),
// read as the loader reads a record file's samples (core/io/scenario_loader.cc): scaled to m/s^2
// and by `scale`, cut at `duration` (0: whole), `tail` s of rest after it.
PyScenario WithRecord(const PyScenario& base, py::array_t<double, py::array::c_style | py::array::forcecast> samples,
                      double dt, const std::string& units, double scale, double duration, double tail,
                      const std::string& name) {
  const std::string where = base.scenario->source_file + " (record given as an array)";
  if (samples.ndim() != 1) {
    throw InputError(where + ": excitation.acceleration: must be a 1-D array of samples (got " +
                     std::to_string(samples.ndim()) + " dimensions)");
  }
  const std::size_t size = static_cast<std::size_t>(samples.shape(0));
  if (size < 2) throw InputError(where + ": excitation.acceleration: must hold at least 2 samples (got " + std::to_string(size) + ")");
  const double* values = samples.data();
  for (std::size_t i = 0; i < size; ++i) {
    if (!std::isfinite(values[i])) {
      throw InputError(where + ": excitation.acceleration[" + std::to_string(i) + "]: must be a finite number (got " +
                       Number(values[i]) + ")");
    }
  }
  auto require = [&](bool ok, const std::string& key, const std::string& rule, double value) {
    if (!ok) throw InputError(where + ": excitation." + key + ": " + rule + " (got " + Number(value) + ")");
  };
  require(std::isfinite(dt) && dt > 0, "dt", "must be > 0 s", dt);
  require(std::isfinite(scale), "scale", "must be a finite number", scale);
  require(std::isfinite(duration) && duration >= 0, "duration", "must be > 0 s (0 or absent: the whole record)", duration);
  require(std::isfinite(tail) && tail >= 0, "tail", "must be >= 0 s", tail);

  auto scenario = std::make_shared<Scenario>(*base.scenario);
  Excitation& excitation = scenario->excitation;
  RecordExcitation& record = excitation.motion.emplace<RecordExcitation>();
  record.file = name;
  record.format = RecordFormat::kColumn;
  record.units = ParseUnits(where, units);
  record.dt = dt;
  record.scale = scale;
  record.duration = duration;
  excitation.tail = tail;
  std::size_t count = size;
  if (duration > 0.0) count = std::min(count, static_cast<std::size_t>(std::floor(duration / dt + 1e-9)) + 1);
  const double to_si = RecordUnitsToSi(record.units);
  record.sample_dt = dt;
  record.acceleration.resize(count);
  for (std::size_t i = 0; i < count; ++i) record.acceleration[i] = values[i] * to_si * record.scale;
  excitation.duration = static_cast<double>(count - 1) * dt;
  // The loader's limit on the rows the engines hold (1e8, core/io/scenario_loader.cc).
  const double rows = excitation.end_time() / scenario->simulation.output_dt;
  require(rows <= 1e8, "acceleration", "with simulation.output_dt gives more than 1e8 output rows", rows);

  PyScenario made;
  made.scenario = scenario;
  return made;
}

}  // namespace

void BindScenario(py::module_& module) {
  py::class_<PyScenario>(module, "Scenario", "A validated scenario (docs/scenario.md); see slidelab.load.")
      .def_property_readonly("name", [](const PyScenario& s) { return s.scenario->name; }, "the outputs' name")
      .def_property_readonly("description", [](const PyScenario& s) { return s.scenario->description; })
      .def_property_readonly("source_file", [](const PyScenario& s) { return s.scenario->source_file; },
                             "the file (or 'dict') it was read from, as messages name it")
      .def_property_readonly("path", [](const PyScenario& s) { return s.path; }, "the scenario file; '' when not from a file")
      .def_property_readonly("removals", [](const PyScenario& s) { return s.removals; })
      .def_property_readonly("values", [](const PyScenario& s) { return s.values; })
      .def_property_readonly("has_array_record", [](const PyScenario& s) {
        const RecordExcitation* record = s.scenario->excitation.record();
        return record != nullptr && record->path.empty() && s.path.empty();
      })
      .def("to_json", [](const PyScenario& s) { return ScenarioToJson(*s.scenario).dump(); },
           "The resolved scenario as JSON text, keyed as the file is (what a run JSON's 'scenario' holds).")
      .def("modes_json", [](const PyScenario& s) { return cli::ModesJson(*s.scenario).dump(); },
           "The fixed-base modes as JSON text (slidelab modes --json).")
      .def("record_samples", [](const PyScenario& s) {
        const RecordExcitation* record = s.scenario->excitation.record();
        if (!record) return py::array_t<double>(0);
        return py::array_t<double>(static_cast<py::ssize_t>(record->acceleration.size()), record->acceleration.data());
      }, "A copy of the record's samples as run (m/s^2, scaled); empty for a sine or a pulse.")
      .def("record_dt", [](const PyScenario& s) {
        const RecordExcitation* record = s.scenario->excitation.record();
        return record ? record->sample_dt : 0.0;
      })
      .def("with_record", &WithRecord, py::arg("acceleration"), py::arg("dt"), py::arg("units") = "g",
           py::arg("scale") = 1.0, py::arg("duration") = 0.0, py::arg("tail") = 0.0, py::arg("name") = "array");
  module.def("load_file", &Load, py::arg("path"), py::arg("removals"), py::arg("values"));
  module.def("load_text", &FromText, py::arg("text"), py::arg("source_name"), py::arg("base_dir"));
}

}  // namespace slidelab::python
