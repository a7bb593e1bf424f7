// slidelab render (SCENARIO | RESULT.json)... [--engines a,b] [--out DIR] [--size WxH] [--fps F]
//   [--from T0 --to T1] [--slow-motion K] [--exaggerate X] [--msaa N] [--frames | --still T] [--name NAME]
#include <cmath>
#include <filesystem>
#include <iostream>
#include <limits>
#include <optional>
#include <utility>

#include <fmt/format.h>

#include "cli/common/commands.h"
#include "cli/common/engine_progress.h"
#include "cli/common/output_name.h"
#include "cli/common/record_readout.h"
#include "core/base/error.h"
#include "core/io/result_reader.h"
#include "core/io/scenario_loader.h"
#include "engines/api/engine_registry.h"
#include "render/animation.h"
#include "render/render_job.h"
#include "render/video_encoder.h"
#include "engines/builtin_engines.h"

namespace slidelab::cli {

namespace {

struct RenderOptions {
  std::vector<std::string> inputs;
  std::string engines = "coupled";
  std::string out = "out";
  std::string size = "1280x720";
  double fps = 30.0;
  std::optional<double> from, to;
  double slow_motion = 1.0;
  double exaggerate = 1.0;
  int msaa = 4;
  bool frames = false;
  bool progress = true;  // the engines' and the frames' progress lines on a terminal
  std::optional<double> still;
  std::string name;  // --name: the output's name instead of the scenario's
  ScenarioOptions scenario;
};

void ParseSize(const std::string& text, int* width, int* height) {
  const std::size_t x = text.find('x');
  std::size_t used_w = 0, used_h = 0;
  try {
    if (x == std::string::npos) throw std::invalid_argument("no x");
    *width = std::stoi(text.substr(0, x), &used_w);
    *height = std::stoi(text.substr(x + 1), &used_h);
  } catch (const std::exception&) {
    throw InputError("--size must be WIDTHxHEIGHT in pixels, e.g. 1280x720 (got '" + text + "')");
  }
  if (used_w != x || used_h != text.size() - x - 1 || *width < 16 || *height < 16 || *width > 8192 || *height > 8192) {
    throw InputError("--size must be WIDTHxHEIGHT with each 16..8192 pixels (got '" + text + "')");
  }
}

bool IsResultJson(const std::string& path) { return std::filesystem::path(path).extension() == ".json"; }

// The output's name: one tile <scenario>.<engine>; several join what differs with '+' (a failed
// run's tile counts: the name does not depend on which runs failed).
std::string OutputStem(const std::vector<render::AnimationTile>& tiles) {
  std::vector<std::pair<std::string, std::string>> runs;  // scenario, engine
  for (const auto& tile : tiles) {
    runs.emplace_back(tile.result ? tile.result->scenario->name : tile.scenario,
                      tile.result ? tile.result->engine : tile.engine);
  }
  bool one_scenario = true, one_engine = true;
  for (const auto& [scenario, engine] : runs) {
    one_scenario = one_scenario && scenario == runs.front().first;
    one_engine = one_engine && engine == runs.front().second;
  }
  std::string scenarios, engines, both;
  for (const auto& [scenario, engine] : runs) {
    const std::string sep = both.empty() ? "" : "+";
    scenarios += sep + scenario;
    engines += sep + engine;
    both += sep + scenario + "." + engine;
  }
  if (one_scenario) return runs.front().first + "." + engines;
  if (one_engine) return scenarios + "." + runs.front().second;
  return both;
}

// The window shown and the still's time, checked before any engine runs: a scenario's runs cover
// [0, its end time] (motion and tail), a result JSON its own rows; the window must lie in what every
// input covers.
void CheckTimes(const RenderOptions& options, const std::vector<Scenario>& scenarios, const std::vector<Result>& results) {
  double start = -std::numeric_limits<double>::infinity(), end = std::numeric_limits<double>::infinity();
  for (const auto& scenario : scenarios) {
    start = std::max(start, 0.0);
    end = std::min(end, scenario.excitation.end_time());
  }
  for (const auto& r : results) {
    start = std::max(start, r.columns.front().front());
    end = std::min(end, r.columns.front().back());
  }
  const double from = options.from.value_or(start), to = options.to.value_or(end);
  // The slack of the animation's own check (render/animation.cc): rounding of the last row's time.
  if (!(from >= start - 1e-9 && to <= end + 1e-9 && from < to)) {
    throw InputError(fmt::format("--from {} --to {}: the window must satisfy {} <= from < to <= {} (the time every "
                                 "input covers)", from, to, start, end));
  }
  if (options.still && !(*options.still >= from && *options.still <= to)) {
    throw InputError(fmt::format("--still {}: the time must lie in the window shown, {} .. {} s", *options.still, from, to));
  }
}

int Render(const RenderOptions& options) {
  int width = 0, height = 0;
  ParseSize(options.size, &width, &height);
  if (!options.frames && !options.still && (width % 2 || height % 2)) {
    throw InputError("--size " + options.size + ": MP4 (yuv420p) needs an even width and height (or use --frames)");
  }
  if (!(options.exaggerate > 0) || !std::isfinite(options.exaggerate)) {
    throw InputError(fmt::format("--exaggerate must be a positive number (got {})", options.exaggerate));
  }
  if (options.msaa < 1) throw InputError("--msaa must be 1 (off) or more samples a pixel (got " + std::to_string(options.msaa) + ")");
  const bool video = !options.frames && !options.still;
  // Check the environment before any engine runs: a missing ffmpeg or GL context fails at once.
  if (video) render::FindFfmpeg();
  const auto context = render::CreateOffscreenContext();
  (void)render::FrameTimes(0, 1, options.fps, options.slow_motion);  // validates --fps and --slow-motion

  const std::vector<Override> overrides = ScenarioOverrides(options.scenario);
  const std::vector<std::string> engines = ParseEngineList(EngineRegistry::Global(), options.engines);
  std::vector<Result> results;
  std::vector<Scenario> loaded;
  for (const auto& input : options.inputs) {
    if (IsResultJson(input)) {
      results.push_back(ReadResult(input, BuiltinScenarioSections()));
    } else {
      loaded.push_back(LoadScenario(input, BuiltinScenarioSections(), overrides));
      const std::string readout = RecordReadout(loaded.back());
      if (!readout.empty()) std::cerr << loaded.back().name << ": " << readout << "\n";
    }
  }
  if (!options.name.empty()) {
    // One input: a scenario (run with each engine) or a result JSON; its tiles take the name.
    if (options.inputs.size() != 1) {
      throw InputError("--name " + options.name + ": names the output of one input (got " +
                       std::to_string(options.inputs.size()) + ")");
    }
    if (results.empty()) ApplyOutputName(options.name, &loaded);
    CheckOutputName(options.name);
    for (auto& result : results) {
      Scenario renamed = *result.scenario;
      renamed.name = options.name;
      result.scenario = std::make_shared<const Scenario>(std::move(renamed));
    }
  }
  CheckTimes(options, loaded, results);
  CheckOutputFolder(options.out);
  std::vector<std::shared_ptr<const Scenario>> scenarios;  // shared with the Results
  for (auto& scenario : loaded) scenarios.push_back(std::make_shared<const Scenario>(std::move(scenario)));
  int exit_code = kExitOk;
  // The tiles in order: each a Result's index, or a failed run (index -1) drawn with its reason.
  std::vector<render::AnimationTile> order;
  std::vector<int> order_result;
  for (std::size_t i = 0; i < results.size(); ++i) {
    order.push_back({});
    order_result.push_back(static_cast<int>(i));
  }
  std::string failures;
  for (const auto& shared_scenario : scenarios) {
    const Scenario& scenario = *shared_scenario;
    for (const auto& engine_name : engines) {
      try {
        results.push_back(RunWithProgress(EngineRegistry::Global().Get(engine_name), shared_scenario, options.progress));
        std::cerr << "ran " << scenario.name << " with " << engine_name << " (" << results.back().wall_time_s << " s)\n";
        order.push_back({});
        order_result.push_back(static_cast<int>(results.size()) - 1);
      } catch (const UnsupportedError& error) {
        std::cerr << "slidelab: skipped: " << error.what() << "\n";
        if (exit_code != kExitRunFailed) exit_code = kExitUnsupported;
      } catch (const RunError& error) {
        // The other runs are still drawn; this one's tile says why it has no scene, and the command
        // ends with exit 4.
        std::cerr << "slidelab: run failed: " << scenario.name << " with " << engine_name << ": " << error.what() << "\n";
        failures += std::string(failures.empty() ? "" : "; ") + scenario.name + " with " + engine_name + ": " + error.what();
        exit_code = kExitRunFailed;
        order.push_back({nullptr, engine_name, scenario.name, error.what()});
        order_result.push_back(-1);
      }
    }
  }
  if (results.empty() && !failures.empty()) throw RunError("nothing to render: every run failed (" + failures + ")");
  if (results.empty()) throw UnsupportedError("nothing to render: no engine could run the scenarios");

  render::AnimationSettings settings;
  settings.width = width;
  settings.height = height;
  settings.exaggeration = options.exaggerate;
  double start = -std::numeric_limits<double>::infinity(), end = std::numeric_limits<double>::infinity();
  for (const auto& r : results) {
    start = std::max(start, r.columns.front().front());
    end = std::min(end, r.columns.front().back());
  }
  settings.from = options.from.value_or(start);
  settings.to = options.to.value_or(end);
  for (std::size_t i = 0; i < order.size(); ++i) {
    if (order_result[i] >= 0) order[i].result = &results[order_result[i]];
  }
  const render::Animation animation(order, settings);

  render::OutputSettings output;
  output.fps = options.fps;
  output.slow_motion = options.slow_motion;
  output.samples = options.msaa;
  output.png_frames = options.frames;
  output.progress = options.progress;  // drawn only when stderr is a terminal
  const std::string stem = OutputStem(order);
  if (options.still) {
    const std::string png = (std::filesystem::path(options.out) / fmt::format("{}.t{:g}.png", stem, *options.still)).string();
    render::RenderStill(animation, *context, options.msaa, *options.still, png);
    std::cerr << "wrote " << png << "\n";
    return exit_code;
  }
  const std::string path = (std::filesystem::path(options.out) / (options.frames ? stem + ".frames" : stem + ".mp4")).string();
  const render::RenderReport report = render::RenderAnimation(animation, *context, output, path);
  std::cerr << "wrote " << report.output << " (" << report.frames << " frames of " << width << "x" << height << ", "
            << report.wall_time_s << " s; " << context->description() << ")\n";
  return exit_code;
}

}  // namespace

void AddRenderCommand(CLI::App& app, Action* action) {
  auto options = std::make_shared<RenderOptions>();
  CLI::App* command = app.add_subcommand(
      "render", "draw runs off-screen as an MP4 (or PNG frames), side by side; a scenario is run first, a result "
                "JSON redrawn");
  command->add_option("input", options->inputs, "scenario file(s) (YAML) and/or result JSON(s) written by run")->required();
  command->add_option("--engines", options->engines, "engines to run each scenario with (comma-separated)")
      ->capture_default_str();
  command->add_option("--out", options->out, "output folder")->capture_default_str();
  command->add_option("--size", options->size, "frame size WIDTHxHEIGHT in pixels")->capture_default_str();
  command->add_option("--fps", options->fps, "video frames per second")->capture_default_str();
  command->add_option("--from", options->from, "start of the window shown, s (default: the start of the runs)");
  command->add_option("--to", options->to, "end of the window shown, s (default: the end of the shortest run)");
  command->add_option("--slow-motion", options->slow_motion, "play K times slower than the motion")->capture_default_str();
  command->add_option("--exaggerate", options->exaggerate, "draw sliding and deformation X times larger (shown on screen)")
      ->capture_default_str();
  command->add_option("--msaa", options->msaa, "multisampling, samples a pixel (1: off)")->capture_default_str();
  auto* frames = command->add_flag("--frames", options->frames, "write PNG frames to DIR/<name>.frames/ instead of an MP4");
  command->add_option("--still", options->still, "write only the frame at time T (s) as DIR/<name>.t<T>.png")
      ->excludes(frames);
  AddOutputNameOption(command, &options->name);
  AddProgressFlag(command, &options->progress);
  AddScenarioOptions(command, &options->scenario);
  command->callback([action, options] { *action = [options] { return Render(*options); }; });
}

}  // namespace slidelab::cli
