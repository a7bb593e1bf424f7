// slidelab._slidelab: the extension behind `import slidelab` (python/slidelab/__init__.py wraps it).
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "core/base/error.h"
#include "core/base/memory_reuse.h"
#include "core/io/result_writer.h"
#include "engines/api/engine_registry.h"
#include "bindings.h"

PYBIND11_MODULE(_slidelab, module) {
  namespace py = pybind11;
  using namespace slidelab;
  module.doc() = "slidelab's C++ core: scenarios, engines, results, batch, compare, validate, render.";
  // As the slidelab command does (core/base/memory_reuse.h): repeated runs in one process do not pay
  // the page faults of building a Result again.
  KeepFreedMemoryForReuse();
  // The command's error kinds, as Python exceptions with the same messages (exit codes 2, 3, 4).
  static py::exception<InputError> input_error(module, "InputError", PyExc_ValueError);
  static py::exception<UnsupportedError> unsupported_error(module, "UnsupportedError", PyExc_RuntimeError);
  static py::exception<RunError> run_error(module, "RunError", PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr error) {
    try {
      if (error) std::rethrow_exception(error);
    } catch (const InputError& e) {
      PyErr_SetString(input_error.ptr(), e.what());
    } catch (const UnsupportedError& e) {
      PyErr_SetString(unsupported_error.ptr(), e.what());
    } catch (const RunError& e) {
      PyErr_SetString(run_error.ptr(), e.what());
    }
  });
  module.attr("__version__") = SlidelabVersion();
  module.def("engines", [] { return EngineRegistry::Global().names(); }, "Every engine this build knows.");
  module.def("compiled_engines", [] { return EngineRegistry::Global().compiled_names(); },
             "The engines this build can run.");
  slidelab::python::BindScenario(module);
  slidelab::python::BindResult(module);
  slidelab::python::BindBatch(module);
  slidelab::python::BindVerbs(module);
}
