// The engine table of docs/engines.md: every engine of the registry (native and physics, whatever
// was compiled in) on every agreement case (scenarios/agreement/*.yaml), printed as one Markdown
// table. Each case's reference (its compare.reference) runs first; every other engine is measured
// against it with compare's own metrics, events and tolerances (core/compare), so a cell says what
// `slidelab compare` would: the error, the slip events matched, the verdict, plus the CPU time per
// simulated second (the median of --repeat runs) and the engine's step.
//
//   build/bench/engine_table [--cases DIR] [--repeat N] [--engines a,b,...]
//
// Exits 0 when every judged cell passes, 1 when one fails (its cell says FAIL), 2 on bad arguments.
#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "core/base/error.h"
#include "core/base/memory_reuse.h"
#include "core/compare/compare_metrics.h"
#include "core/compare/compare_section.h"
#include "core/compare/compare_verdicts.h"
#include "core/io/scenario_loader.h"
#include "engines/api/engine_registry.h"
#include "engines/builtin_engines.h"

namespace slidelab {
namespace {

// s, CPU time of this thread (the engines run on it; the load of other processes inflates it less
// than wall time).
double ThreadCpuSeconds() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

struct TimedRun {
  Result result;
  double cpu_ms_per_sim_s = 0.0;  // median over the repeats
};

TimedRun RunTimed(const Engine& engine, const Scenario& scenario, int repeat) {
  std::vector<double> costs;
  std::optional<Result> last;
  for (int i = 0; i < repeat; ++i) {
    const double start = ThreadCpuSeconds();
    last = engine.Run(scenario);
    costs.push_back(1e3 * (ThreadCpuSeconds() - start) / scenario.excitation.end_time());
  }
  std::sort(costs.begin(), costs.end());
  return {std::move(*last), costs[costs.size() / 2]};
}

// The step the engine ran with: a physics engine's engines.<name>.step (echoed in its engine_info),
// else the native engine's scheme (exact between located events unless it says otherwise).
std::string StepUsed(const Result& result) {
  const auto& info = result.engine_info;
  if (info.contains("settings") && info["settings"].is_object() && info["settings"].contains("step_s")) {
    return fmt::format("{:g} s", info["settings"]["step_s"].get<double>());
  }
  if (info.contains("scheme") && info["scheme"].is_string()) return info["scheme"].get<std::string>();
  return "exact";
}

// The one error figure of a cell: the relative peak-to-peak sliding where the reference slides; where
// it does not, the largest plate-acceleration NRMSE of a flexible body, or the largest sliding (m) of
// a rigid block that must stick.
std::string ErrorFigure(const CompareMetrics& metrics, const Result& candidate, const Scenario& scenario) {
  const std::vector<MetricValue> values = MetricValues(metrics);
  auto value = [&](const std::string& key) {
    for (const auto& v : values) {
      if (v.key == key) return v.value;
    }
    return std::nan("");
  };
  if (metrics.sliding_peak_to_peak.reference > 0.0) return fmt::format("ptp {:.2g}", value("sliding_peak_to_peak_rel"));
  if (scenario.body.node_count() > 0) return fmt::format("plate {:.2g}", value("nrmse_plate_acc"));
  double largest = 0.0;
  const auto& sliding = candidate.column("sliding_disp");
  for (double s : sliding) largest = std::max(largest, std::abs(s));
  return fmt::format("{:.2g} m", largest);
}

std::vector<std::string> SplitList(const std::string& text) {
  std::vector<std::string> items;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    if (!item.empty()) items.push_back(item);
  }
  return items;
}

int Main(int argc, char** argv) {
  std::string cases_dir = std::string(SLIDELAB_SOURCE_DIR) + "/scenarios/agreement";
  int repeat = 1;
  const EngineRegistry& registry = EngineRegistry::Global();
  std::vector<std::string> engines = registry.names();
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool has_value = i + 1 < argc;
    if (arg == "--cases" && has_value) {
      cases_dir = argv[++i];
    } else if (arg == "--repeat" && has_value) {
      repeat = std::atoi(argv[++i]);
    } else if (arg == "--engines" && has_value) {
      engines = SplitList(argv[++i]);
    } else {
      std::cerr << "usage: engine_table [--cases DIR] [--repeat N] [--engines a,b,...]\n";
      return 2;
    }
  }
  if (repeat < 1) {
    std::cerr << "engine_table: --repeat must be at least 1\n";
    return 2;
  }
  for (const auto& name : engines) {
    if (!registry.known(name)) {
      std::cerr << "engine_table: unknown engine " << name << "\n";
      return 2;
    }
  }
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(cases_dir)) {
    if (entry.path().extension() == ".yaml") files.push_back(entry.path().string());
  }
  std::sort(files.begin(), files.end());

  std::map<std::string, std::string> steps;  // engine -> the step it used (the first case that ran)
  std::vector<std::vector<std::string>> rows;
  bool any_failed = false;
  for (const auto& file : files) {
    const Scenario scenario = LoadScenario(file, BuiltinScenarioSections());
    const std::string reference = SectionText(scenario, CompareSectionSpec(), "reference");
    CompareSettings settings = CompareSettingsOf(scenario);
    settings.window = CompareWindowOf(scenario);
    std::cerr << "engine_table: " << std::filesystem::path(file).stem().string() << "\n";
    const TimedRun ref = RunTimed(registry.Get(reference), scenario, repeat);
    steps.emplace(reference, StepUsed(ref.result));
    std::vector<std::string> row = {std::filesystem::path(file).stem().string()};
    for (const auto& name : engines) {
      if (name == reference) {
        row.push_back(fmt::format("reference, {:.3g} ms", ref.cpu_ms_per_sim_s));
        continue;
      }
      if (!registry.compiled(name)) {
        row.push_back("not compiled");
        continue;
      }
      const Engine& engine = registry.Get(name);
      if (engine.CannotRun(scenario)) {
        row.push_back("refused");
        continue;
      }
      TimedRun run;
      try {
        run = RunTimed(engine, scenario, repeat);
      } catch (const RunError& error) {
        row.push_back("run failed");
        std::cerr << "engine_table: " << name << ": " << error.what() << "\n";
        any_failed = true;
        continue;
      }
      steps.emplace(name, StepUsed(run.result));
      const CompareMetrics metrics = CompareResults(ref.result, run.result, settings);
      const auto verdicts = Judge(MetricValues(metrics),
                                  TolerancesFor(scenario, name, registry.Entry(name).agreement_tolerances));
      bool judged = false;
      for (const auto& v : verdicts) judged = judged || v.state != VerdictState::kNotJudged;
      const bool failed = AnyFailed(verdicts);
      any_failed = any_failed || failed;
      row.push_back(fmt::format("{}, {}/{}, {:.3g} ms, {}", ErrorFigure(metrics, run.result, scenario),
                                metrics.events.matched, metrics.events.reference_events, run.cpu_ms_per_sim_s,
                                failed ? "FAIL" : judged ? "pass" : "not judged"));
    }
    rows.push_back(row);
  }

  std::cout << "| case |";
  for (const auto& name : engines) std::cout << " " << name << " |";
  std::cout << "\n|---|";
  for (std::size_t i = 0; i < engines.size(); ++i) std::cout << "---|";
  std::cout << "\n| step used |";
  for (const auto& name : engines) std::cout << " " << (steps.count(name) ? steps[name] : "-") << " |";
  std::cout << "\n";
  for (const auto& row : rows) {
    std::cout << "|";
    for (const auto& cell : row) std::cout << " " << cell << " |";
    std::cout << "\n";
  }
  return any_failed ? 1 : 0;
}

}  // namespace
}  // namespace slidelab

int main(int argc, char** argv) {
  slidelab::KeepFreedMemoryForReuse();
  try {
    return slidelab::Main(argc, argv);
  } catch (const std::exception& error) {
    std::cerr << "engine_table: " << error.what() << "\n";
    return 2;
  }
}
