// The verbs whose logic lives in the command (compare, validate, render, batch from a manifest), run
// in-process through the very options and actions `slidelab` registers (cli/common/commands.h), so
// Python gets the command's checks, files and exit codes.
#include <pybind11/stl.h>

#include <iostream>

#include "bindings.h"
#include "cli/common/commands.h"
#include "core/base/error.h"

namespace slidelab::python {

namespace {

// Runs `slidelab ARGS...` (args without the program's name) as cli/main.cc does and returns its exit
// code: 0, 1 (a tolerance failed) or 4 (a run failed, reported in the outputs). Bad input, an engine
// that cannot run and a failed run raise InputError, UnsupportedError and RunError instead.
int Command(std::vector<std::string> args) {
  CLI::App app{"slidelab"};
  app.require_subcommand(1);
  cli::Action action;
  cli::AddAllCommands(app, &action);
  std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 parses a reversed vector
  try {
    app.parse(reversed);
  } catch (const CLI::ParseError& error) {
    throw InputError(std::string("slidelab ") + (args.empty() ? "" : args.front()) + ": " + error.what());
  }
  py::gil_scoped_release release;
  try {
    return action();
  } catch (const CheckFailed& error) {
    std::cerr << "slidelab: check failed: " << error.what() << "\n";
    return kExitCheckFailed;
  }
}

}  // namespace

void BindVerbs(py::module_& module) {
  module.def("command", &Command, py::arg("args"),
             "Runs a slidelab verb in this process (e.g. ['compare', 'a.yaml', '--out', 'dir']); returns its exit code.");
}

}  // namespace slidelab::python
