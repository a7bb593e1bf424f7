#pragma once
// The pieces of the extension slidelab._slidelab (docs/python.md), one file each: scenarios, results
// and runs, the batch over in-memory records, and the verbs (compare, validate, render) run in-process.

#include <pybind11/pybind11.h>

#include <memory>
#include <string>
#include <vector>

#include "core/io/scenario_loader.h"
#include "core/model/scenario.h"

namespace slidelab::python {

namespace py = pybind11;

// A loaded, validated scenario and where it came from (a file and its overrides, or text), so that
// the verbs that read files (compare, validate) can be given it again.
struct PyScenario {
  std::shared_ptr<const Scenario> scenario;
  std::string path;                 // the scenario file; empty when loaded from text (a dict)
  std::vector<std::string> removals;  // --unset key paths
  std::vector<std::string> values;    // --set key=value texts
};

void BindScenario(py::module_& module);
void BindResult(py::module_& module);
void BindBatch(py::module_& module);
void BindVerbs(py::module_& module);

}  // namespace slidelab::python
