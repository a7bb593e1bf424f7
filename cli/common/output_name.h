#pragma once
// Output names: `--name` (the outputs' name instead of the scenario's `name:`), and the warning
// given when a run JSON from a different resolved scenario is about to be replaced.

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "core/model/scenario.h"

namespace slidelab::cli {

// Registers --name NAME on a verb.
void AddOutputNameOption(CLI::App* command, std::string* name);

// Throws InputError for a --name with spaces or slashes (it names files).
void CheckOutputName(const std::string& name);

// With a non-empty `name`, names the one scenario's outputs by it (scenario.name). Throws
// InputError for a name with spaces or slashes, or when there is not exactly one scenario.
void ApplyOutputName(const std::string& name, std::vector<Scenario>* scenarios);

// Throws InputError when --out cannot be a folder: it, or the nearest part of it that exists, is a
// file; or it cannot be written (a read-only folder or mount: a file cannot be made in it, or in the
// nearest existing parent when it is still to be made). Checked before anything runs (the folder
// itself is made when the first output is written).
void CheckOutputFolder(const std::string& out);

// Throws InputError when `path`, an output about to be written, is a folder (or anything but a
// regular file): the rename into place would fail after the run.
void CheckOutputTarget(const std::string& path);

// Warns on stderr when `json_path` exists and its scenario_hash differs from `scenario`'s: the
// output about to be replaced came from a different resolved scenario. Silent when the file is
// absent, unreadable or carries no hash (written before slidelab wrote one).
void WarnIfReplacingOtherScenario(const std::string& json_path, const Scenario& scenario);

}  // namespace slidelab::cli
