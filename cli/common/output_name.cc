#include "cli/common/output_name.h"

#include <nlohmann/json.hpp>

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "core/base/error.h"
#include "core/io/scenario_hash.h"

namespace slidelab::cli {

void AddOutputNameOption(CLI::App* command, std::string* name) {
  command->add_option("--name", *name,
                      "name the outputs NAME instead of the scenario's name: (a word without spaces or slashes; "
                      "one scenario)");
}

void CheckOutputName(const std::string& name) {
  // The scenario's own name rule (core/model/scenario.h).
  if (const std::string rule = NameRuleBroken(name); !rule.empty()) throw InputError("--name " + name + ": " + rule);
}

void ApplyOutputName(const std::string& name, std::vector<Scenario>* scenarios) {
  if (name.empty()) return;
  CheckOutputName(name);
  if (scenarios->size() != 1) {
    throw InputError("--name " + name + ": names the outputs of one scenario (got " + std::to_string(scenarios->size()) + ")");
  }
  scenarios->front().name = name;
}

void CheckOutputFolder(const std::string& out) {
  std::error_code error;
  std::filesystem::path existing = out;
  while (!existing.empty() && !std::filesystem::exists(existing, error)) existing = existing.parent_path();
  if (!existing.empty() && !std::filesystem::is_directory(existing, error)) {
    throw InputError("--out " + out + ": " + (existing == std::filesystem::path(out) ? "is a file" : existing.string() + " is a file") +
                     ", not a folder");
  }
  const std::string folder = existing.empty() ? "." : existing.string();
  const bool is_out = existing == std::filesystem::path(out);
  // A file made and removed at once tells what access() would not (a read-only mount, an ACL); a
  // folder still to be made needs its nearest existing parent writable.
  if (is_out) {
    // Named as a temporary, so that one left by a kill right here is removed by the next write.
    const std::string probe = (std::filesystem::path(folder) / (".slidelab-probe.tmp-" + std::to_string(::getpid()))).string();
    const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
    if (fd < 0) {
      const int reason = errno;
      if (reason != EEXIST) {
        throw InputError("--out " + out + ": the folder cannot be written (" + std::strerror(reason) + ")");
      }
    } else {
      ::close(fd);
      ::unlink(probe.c_str());
    }
  } else if (::access(folder.c_str(), W_OK | X_OK) != 0) {
    throw InputError("--out " + out + ": " + folder + " cannot be written, so the folder cannot be made (" +
                     std::strerror(errno) + ")");
  }
}

void CheckOutputTarget(const std::string& path) {
  std::error_code error;
  if (std::filesystem::exists(path, error) && !std::filesystem::is_regular_file(path, error)) {
    throw InputError(path + ": an output goes there, but it is " +
                     (std::filesystem::is_directory(path, error) ? "a folder" : "not a regular file") +
                     "; remove it or use another --out or --name");
  }
}

void WarnIfReplacingOtherScenario(const std::string& json_path, const Scenario& scenario) {
  std::error_code missing;
  if (!std::filesystem::is_regular_file(json_path, missing)) return;
  std::string previous;
  try {
    std::ifstream in(json_path);
    const nlohmann::json existing = nlohmann::json::parse(in);
    if (!existing.contains("scenario_hash") || !existing["scenario_hash"].is_string()) return;
    previous = existing["scenario_hash"].get<std::string>();
  } catch (const nlohmann::json::exception&) {
    return;  // not a run JSON slidelab wrote: nothing to tell
  }
  const std::string current = ScenarioHash(scenario);
  if (previous == current) return;
  std::cerr << "slidelab: warning: replacing " << json_path << ", written from a different scenario (scenario_hash "
            << previous << ", now " << current << "); use --name to keep both\n";
}

}  // namespace slidelab::cli
