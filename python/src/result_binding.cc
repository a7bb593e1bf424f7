// Results from Python: runs through the registry's engines (the GIL released), every channel a
// read-only numpy view on the Result's own storage, the summary and the run files of `slidelab run`.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <optional>

#include "bindings.h"
#include "cli/common/output_name.h"
#include "core/base/error.h"
#include "core/io/result_writer.h"
#include "core/model/summary.h"
#include "engines/api/engine_registry.h"

namespace slidelab::python {

namespace {

// What a Python Result holds: the C++ Result (whose columns the channel arrays view) and its summary,
// computed on first use as `slidelab run` computes it.
struct PyResult {
  Result result;
  std::optional<Summary> summary;
  const Summary& summarized() {
    if (!summary) summary = Summarize(result);
    return *summary;
  }
};

// A read-only numpy array over column `index`, whose base is the Python Result: the array keeps the
// Result alive and no value is copied.
py::array ChannelView(py::object owner, int index) {
  PyResult& held = owner.cast<PyResult&>();
  const std::vector<double>& column = held.result.columns[static_cast<std::size_t>(index)];
  py::array view(py::dtype::of<double>(), {static_cast<py::ssize_t>(column.size())}, {static_cast<py::ssize_t>(sizeof(double))},
                 column.data(), owner);
  view.attr("setflags")(py::arg("write") = false);
  return view;
}

int ChannelIndex(const PyResult& held, const std::string& name) {
  const int index = held.result.channel_index(name);
  if (index < 0) {
    std::string known;
    for (const auto& channel : held.result.channels) known += (known.empty() ? "" : ", ") + channel.name;
    throw py::key_error("no channel '" + name + "' (channels: " + known + ")");
  }
  return index;
}

// Runs each engine on the scenario, in order, as `slidelab run` does; the first that cannot run or
// fails raises UnsupportedError or RunError with the command's message.
std::vector<std::shared_ptr<PyResult>> Run(const PyScenario& scenario, const std::vector<std::string>& engines) {
  const EngineRegistry& registry = EngineRegistry::Global();
  std::string list;
  for (const auto& name : engines) list += (list.empty() ? "" : ",") + name;
  if (engines.empty()) throw InputError("run: engines: must name at least one engine (slidelab.engines() lists them)");
  const std::vector<std::string> names = ParseEngineList(registry, list);
  std::vector<const Engine*> resolved;
  for (const auto& name : names) resolved.push_back(&registry.Get(name));
  std::vector<std::shared_ptr<PyResult>> results;
  for (const Engine* engine : resolved) {
    auto held = std::make_shared<PyResult>();
    {
      py::gil_scoped_release release;
      held->result = engine->Run(scenario.scenario);
    }
    results.push_back(std::move(held));
  }
  return results;
}

}  // namespace

void BindResult(py::module_& module) {
  py::class_<PyResult, std::shared_ptr<PyResult>>(module, "Result", "One engine's run of a scenario (docs/outputs.md).")
      .def_property_readonly("engine", [](const PyResult& r) { return r.result.engine; })
      .def_property_readonly("scenario", [](const PyResult& r) {
        PyScenario scenario;
        scenario.scenario = r.result.scenario;
        return scenario;
      }, "the resolved scenario that was run")
      .def_property_readonly("rows", [](const PyResult& r) { return r.result.rows(); })
      .def_property_readonly("channel_names", [](const PyResult& r) {
        std::vector<std::string> names;
        for (const auto& channel : r.result.channels) names.push_back(channel.name);
        return names;
      }, "the channels in CSV order")
      .def_property_readonly("units", [](const PyResult& r) {
        py::dict units;
        for (const auto& channel : r.result.channels) units[py::str(channel.name)] = channel.unit;
        return units;
      })
      .def_property_readonly("wall_time_s", [](const PyResult& r) { return r.result.wall_time_s; },
                             "s, the engine's own run (Engine::Run)")
      .def("channel", [](py::object self, const std::string& name) {
        return ChannelView(self, ChannelIndex(self.cast<PyResult&>(), name));
      }, py::arg("name"), "The channel as a read-only numpy view on the Result's storage (its base is this Result).")
      .def("event_tuples", [](const PyResult& r) {
        std::vector<std::tuple<double, std::string, int>> events;
        for (const auto& event : r.result.events) events.emplace_back(event.time, EventKindName(event.kind), event.direction);
        return events;
      })
      .def("summary_json", [](PyResult& r) { return SummaryToJson(r.summarized()).dump(); })
      .def("run_json", [](PyResult& r) {
        const std::string stem = r.result.scenario->name + "." + r.result.engine;
        return ResultJson(r.result, r.summarized(), stem + ".csv").dump();
      }, "The run JSON `slidelab run` writes, as text.")
      .def("write", [](PyResult& r, const std::string& out_dir) {
        cli::CheckOutputFolder(out_dir);
        cli::WarnIfReplacingOtherScenario(ResultJsonPath(out_dir, r.result.scenario->name, r.result.engine), *r.result.scenario);
        const WrittenFiles files = WriteResult(r.result, r.summarized(), out_dir);
        return std::make_pair(files.csv, files.json);
      }, py::arg("out_dir"), "Writes DIR/<name>.<engine>.csv and .json as `slidelab run` does; returns their paths.");
  module.def("run", &Run, py::arg("scenario"), py::arg("engines"));
}

}  // namespace slidelab::python
