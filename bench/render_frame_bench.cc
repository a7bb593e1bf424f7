// Drawing and reading back one frame of the reference study (fixed and free side by side), with
// and without multisampling (llvmpipe runs 2 samples as 4); composing the scene alone. Target (issue 6): 1280x720 without
// multisampling at 60 frames/s or more. Run: build/bench/render_frame_bench
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <memory>

#include "core/io/scenario_loader.h"
#include "engines/api/engine_registry.h"
#include "render/animation.h"
#include "render/frame_renderer.h"
#include "engines/builtin_engines.h"

namespace slidelab::render {
namespace {

struct Study {
  Study() {
    for (const char* name : {"botero_romo_fixed", "botero_romo_free"}) {
      const Scenario scenario = LoadScenario(std::string(SLIDELAB_SOURCE_DIR "/scenarios/") + name + ".yaml", BuiltinScenarioSections());
      results.push_back(EngineRegistry::Global().Get("coupled").Run(scenario));
    }
    AnimationSettings settings;
    settings.from = 0;
    settings.to = results[0].columns[0].back();
    animation = std::make_unique<Animation>(std::vector<const Result*>{&results[0], &results[1]}, settings);
    context = CreateOffscreenContext();
  }
  std::vector<Result> results;
  std::unique_ptr<Animation> animation;
  std::unique_ptr<GlContext> context;
};

Study& TheStudy() {
  static Study study;
  return study;
}

// CPU seconds of the whole process, every thread (llvmpipe rasterizes on its own threads).
double ProcessCpuSeconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_utime.tv_sec + usage.ru_stime.tv_sec + 1e-6 * (usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

// Frames at successive times 1/30 s apart, as a render does. Besides wall time, reports the CPU
// time a frame costs over all threads: on a shared machine it is the steadier figure.
void DrawAndReadBack(benchmark::State& state, int samples) {
  Study& study = TheStudy();
  FrameRenderer renderer(*study.context, 1280, 720, samples);
  std::vector<TileDrawList> tiles;
  Image image;
  double t = 5.0;
  const double cpu_start = ProcessCpuSeconds();
  for (auto _ : state) {
    study.animation->Compose(t, &tiles);
    renderer.Draw(tiles);
    renderer.ReadBack(&image);
    benchmark::DoNotOptimize(image.rgb.data());
    t += 1.0 / 30;
  }
  state.counters["frames_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["cpu_ms_per_frame"] = 1e3 * (ProcessCpuSeconds() - cpu_start) / static_cast<double>(state.iterations());
}

void BM_Frame1280x720_NoMultisampling(benchmark::State& state) { DrawAndReadBack(state, 1); }
void BM_Frame1280x720_Msaa2(benchmark::State& state) { DrawAndReadBack(state, 2); }
void BM_Frame1280x720_Msaa4(benchmark::State& state) { DrawAndReadBack(state, 4); }

void BM_ComposeScene(benchmark::State& state) {
  Study& study = TheStudy();
  std::vector<TileDrawList> tiles;
  double t = 5.0;
  for (auto _ : state) {
    study.animation->Compose(t, &tiles);
    benchmark::DoNotOptimize(tiles.data());
    t += 1.0 / 30;
  }
}

BENCHMARK(BM_Frame1280x720_NoMultisampling)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Frame1280x720_Msaa2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Frame1280x720_Msaa4)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_ComposeScene)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace slidelab::render

BENCHMARK_MAIN();
