// The batch's speed (docs/batch.md): record parsing in MB/s (column, AT2, K-NET, COSMOS), the newmark and one-mode kernels over
// 18 million samples, and slidelab batch end to end on generated records (reading included).
//   build/bench/batch_bench --benchmark_filter=Parse
//   build/bench/batch_bench --benchmark_filter=Kernel   (newmark and the one-mode kernels)
//   build/bench/batch_bench --benchmark_filter=Batch
//   build/bench/batch_bench --benchmark_filter=SlammerCase   (scheme slammer: summary against engine)
//   build/bench/batch_bench --benchmark_filter=Bundle   (a set the size of SLAMMER's 2,133 records)
#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include "cli/batch/batch_runner.h"
#include "core/io/scenario_loader.h"
#include "core/model/summary.h"
#include "engines/api/engine_registry.h"
#include "engines/builtin_engines.h"
#include "engines/native/slammer_flexible_result.h"
#include "core/kernels/modal_sliding_kernel.h"
#include "core/io/records/record_reader.h"
#include "core/kernels/rigid_block_kernel.h"
#include "core/model/scenario.h"
#include "core/motion/stochastic_motion.h"

namespace slidelab {
namespace {

namespace fs = std::filesystem;

fs::path BenchDir() {
  static const fs::path dir = [] {
    const fs::path made = fs::temp_directory_path() / "slidelab_batch_bench";
    fs::create_directories(made);
    return made;
  }();
  return dir;
}

// A stochastic record of `count` samples (seeded, so every run measures the same data).
std::vector<double> Motion(std::uint64_t seed, std::size_t count, double dt) {
  StochasticMotionParameters p;
  p.seed = seed;
  p.dt = dt;
  p.duration = static_cast<double>(count - 1) * dt;
  return GenerateStochasticMotion(p).acceleration;
}

// Values in g, as SLAMMER's and PEER's files print them.
void AppendValues(const std::vector<double>& acceleration, std::string* text, int per_line) {
  char buffer[32];
  for (std::size_t i = 0; i < acceleration.size(); ++i) {
    const int n = std::snprintf(buffer, sizeof buffer, "%.6E", acceleration[i] / kStandardGravity);
    text->append(buffer, n);
    text->push_back((i + 1) % per_line == 0 ? '\n' : ' ');
  }
  text->push_back('\n');
}

const std::string& LargeFile(RecordFormat format) {
  static std::string column, at2, knet, cosmos;
  std::string& path = format == RecordFormat::kColumn ? column
                      : format == RecordFormat::kAt2  ? at2
                      : format == RecordFormat::kKnet ? knet
                                                      : cosmos;
  if (!path.empty()) return path;
  const std::size_t count = 4'000'000;  // about 50 MB of text
  const std::vector<double> a = Motion(1, count, 0.005);
  std::string text;
  text.reserve(count * 14);
  if (format == RecordFormat::kColumn) {
    AppendValues(a, &text, 1);
  } else if (format == RecordFormat::kAt2) {
    text = "PEER NGA STRONG MOTION DATABASE RECORD\r\nbench\r\nACCELERATION TIME SERIES IN UNITS OF G\r\nNPTS= " +
           std::to_string(count) + ", DT= .0050 SEC\r\n";
    AppendValues(a, &text, 5);
  } else if (format == RecordFormat::kCosmos) {
    // A V2 file's headers (13 text lines, 100 integers, 100 reals with the sampling interval as the
    // 34th), then the acceleration in cm/s2 as its fixed-width (8F10.5) fields.
    text = "Corrected acceleration  (Format v01.20 with 13 text lines) Src: bench\n";
    for (int i = 1; i < 13; ++i) text += "\n";
    text += " 100 Integer-header values follow on  10 lines, Format= (10I8)\n";
    for (int i = 0; i < 10; ++i) text += "    -999    -999    -999    -999    -999    -999    -999    -999    -999    -999\n";
    text += " 100 Real-header values follow on  20 lines, Format= (5F15.6)\n";
    for (int i = 0; i < 100; ++i) {
      text += i == 33 ? "       0.005000" : "    -999.000000";
      if ((i + 1) % 5 == 0) text += '\n';
    }
    text += "   1 Comment line(s) follow, each starting with a \"|\":\n| generated\n";
    char buffer[24];
    std::snprintf(buffer, sizeof buffer, "%8zu", count);
    text += buffer;
    text += " acceleration pts, approx 20000 secs, units=cm/sec2(04), Format=(8F10.5)\n";
    for (std::size_t i = 0; i < count; ++i) {
      const int n = std::snprintf(buffer, sizeof buffer, "%10.5f", a[i] * 100.0);
      text.append(buffer, n);
      if ((i + 1) % 8 == 0) text.push_back('\n');
    }
    text += "\nEnd-of-data for Chan  1 acceleration\n";
  } else {
    text = "Origin Time 2006/01/18\nLat. 0\nLon. 0\nDepth. (km) 1\nMag. 5\nStation Code X\nStation Lat. 0\n"
           "Station Lon. 0\nStation Height(m) 0\nRecord Time 2006/01/18\nSampling Freq(Hz) 200Hz\nDuration Time(s) 1\n"
           "Dir. N-S\nScale Factor      7845(gal)/8223790\nMax. Acc. (gal) 1\nLast Correction 2006\nMemo.\n";
    char buffer[24];
    for (std::size_t i = 0; i < count; ++i) {
      const int n = std::snprintf(buffer, sizeof buffer, "%8ld", static_cast<long>(a[i] * 1000.0) + 8000);
      text.append(buffer, n);
      text.push_back((i + 1) % 8 == 0 ? '\n' : ' ');
    }
  }
  path = (BenchDir() / (std::string("large.") + RecordFormatName(format))).string();
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

void ParseBenchmark(benchmark::State& state, RecordFormat format, double dt) {
  const std::string& path = LargeFile(format);
  const auto bytes = static_cast<std::int64_t>(fs::file_size(path));
  std::size_t values = 0;
  for (auto _ : state) {
    const RecordSamples record = ReadRecord(path, format, dt);  // reading the file included
    values = record.values.size();
    benchmark::DoNotOptimize(record.values.data());
  }
  state.SetBytesProcessed(bytes * state.iterations());
  state.counters["values"] = static_cast<double>(values);
}

void BM_ParseColumn(benchmark::State& state) { ParseBenchmark(state, RecordFormat::kColumn, 0.005); }
void BM_ParseAt2(benchmark::State& state) { ParseBenchmark(state, RecordFormat::kAt2, 0.0); }
void BM_ParseKnet(benchmark::State& state) { ParseBenchmark(state, RecordFormat::kKnet, 0.0); }
void BM_ParseCosmos(benchmark::State& state) { ParseBenchmark(state, RecordFormat::kCosmos, 0.0); }
BENCHMARK(BM_ParseColumn)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_ParseAt2)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_ParseKnet)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_ParseCosmos)->Unit(benchmark::kMillisecond)->MinTime(1.0);

// 2,000 generated records of 9,000 samples (PGA 0.3 g, dt 0.01 s) end to end, made once.
const std::vector<double>& EighteenMillionSamples() {
  static const std::vector<double> all = [] {
    std::vector<double> samples;
    samples.reserve(18'000'000);
    for (std::uint64_t seed = 0; seed < 2000; ++seed) {
      const std::vector<double> one = Motion(seed, 9000, 0.01);
      samples.insert(samples.end(), one.begin(), one.end());
    }
    return samples;
  }();
  return all;
}

// 18 million samples: 2,000 records of 9,000 (PGA 0.3 g), end to end as one record, two-way, at
// ky = range(0) / 100 g.
void BM_NewmarkKernel18M(benchmark::State& state) {
  const std::vector<double>& record = EighteenMillionSamples();
  RigidBlockParameters block;
  const double ky_g = static_cast<double>(state.range(0)) / 100.0;
  block.static_limit = ky_g * kStandardGravity;
  block.kinetic_limit = ky_g * kStandardGravity;
  RigidBlockSummary summary;
  for (auto _ : state) {
    summary = SlideRigidBlock(record, 0.01, block);
    benchmark::DoNotOptimize(summary);
  }
  state.counters["samples"] = static_cast<double>(record.size());
  state.counters["episodes"] = summary.episodes;
}
BENCHMARK(BM_NewmarkKernel18M)->Arg(5)->Arg(10)->Arg(20)->Unit(benchmark::kMillisecond)->MinTime(2.0);

// The one-mode kernels over the same 18 million samples, on the slope of the 3-engine suite below
// (H 20 m, Vs 300 m/s, 5 %), downslope-only, ky = range(1) / 100 g; range(0) 0 decoupled, 1 coupled.
void BM_ModalKernel18M(benchmark::State& state) {
  const std::vector<double>& record = EighteenMillionSamples();
  ModalSlidingParameters slope;
  slope.formulation = state.range(0) == 0 ? ModalFormulation::kDecoupled : ModalFormulation::kCoupled;
  slope.omega = 2.0 * std::numbers::pi / (4.0 * 20.0 / 300.0);
  slope.damping_ratio = 0.05;
  slope.participation = 4.0 / std::numbers::pi;
  slope.total_participation = 2.0 / std::numbers::pi;
  slope.static_limit = slope.kinetic_limit = static_cast<double>(state.range(1)) / 100.0 * kStandardGravity;
  slope.downslope_only = true;
  slope.tail = 2.0;
  ModalSlidingSummary summary;
  for (auto _ : state) {
    summary = SlideModalBody(record, 0.01, slope);
    benchmark::DoNotOptimize(summary);
  }
  state.counters["samples"] = static_cast<double>(record.size());
  state.counters["episodes"] = summary.episodes;
}
BENCHMARK(BM_ModalKernel18M)
    ->Args({0, 5})->Args({0, 10})->Args({0, 20})->Args({1, 5})->Args({1, 10})->Args({1, 20})
    ->Unit(benchmark::kMillisecond)->MinTime(2.0);

// `records` generated column files of 9,000 samples (dt 0.01 s, in g), written once.
std::string WriteSuite(int records, const std::vector<std::string>& engines) {
  const fs::path dir = BenchDir() / "suite";
  fs::create_directories(dir);
  for (int r = 0; r < records; ++r) {
    const fs::path file = dir / ("r" + std::to_string(r) + ".txt");
    if (fs::exists(file)) continue;
    std::string text;
    AppendValues(Motion(1000 + r, 9000, 0.01), &text, 1);
    std::ofstream(file, std::ios::binary) << text;
  }
  std::string manifest = "id,record,dt,ky_g,engine,set\n";
  for (int r = 0; r < records; ++r) {
    for (const char* ky : {"0.05", "0.1", "0.2"}) {
      for (const auto& engine : engines) {
        manifest += "r" + std::to_string(r) + "-" + ky + "-" + engine + ",suite/r" + std::to_string(r) + ".txt,0.01," + ky +
                    "," + engine + ",simulation.output_dt=0.01\n";
      }
    }
  }
  const std::string path = (BenchDir() / ("manifest-" + std::to_string(records) + "-" + std::to_string(engines.size()) + ".csv")).string();
  std::ofstream(path) << manifest;
  return path;
}

// The flexible base of the 3-engine suite: a slope's sliding mass as one shear-beam mode
// (body.kind modal, H 20 m, Vs 300 m/s: T = 0.27 s, 5 % damping), on a horizontal plane with
// downslope-only sliding, the usual Newmark slope convention. On a rigid body decoupled and
// coupled reduce to newmark, which would make the 3-engine figure meaningless.
std::string WriteSlopeScenario() {
  const std::string path = (BenchDir() / "slope.yaml").string();
  std::ofstream(path) << "name: slope\n"
                         "body: {kind: modal, height: 20, shear_wave_velocity: 300, damping: {ratio: 0.05}}\n"
                         "interface: {condition: free, sliding: downslope-only, friction: {static: 0.1, kinetic: 0.1}}\n"
                         "excitation: {kind: pulse, amplitude: 0.0, length: 1.0}\n"
                         "simulation: {output_dt: 0.01}\n";
  return path;
}

// Args: records, engines (1: newmark on the built-in rigid base; 3: newmark, decoupled, coupled on
// the modal slope above).
void BM_Batch(benchmark::State& state) {
  const int records = static_cast<int>(state.range(0));
  const std::vector<std::string> engines = state.range(1) == 1 ? std::vector<std::string>{"newmark"}
                                                               : std::vector<std::string>{"newmark", "decoupled", "coupled"};
  cli::BatchOptions options;
  options.manifest = WriteSuite(records, engines);
  options.out = (BenchDir() / "out").string();
  if (engines.size() == 3) options.scenario = WriteSlopeScenario();
  options.progress = false;
  for (auto _ : state) {
    state.PauseTiming();
    fs::remove_all(options.out);
    state.ResumeTiming();
    benchmark::DoNotOptimize(cli::RunBatch(options));
  }
  state.counters["cases"] = static_cast<double>(records) * 3 * static_cast<double>(engines.size());
}
// One scheme-slammer case, decoupled (0) or coupled (1), through its summary (path 0, what the
// batch runs) or its engine (path 1, a full Result, as before): a 9,000-sample generated record
// (dt 0.01 s, PGA 0.3 g) on SLAMMER's slope (H 20 m, Vs 300 m/s, T = 0.27 s, 25 % total damping),
// ky 0.1 g, downslope-only.
void BM_SlammerCase(benchmark::State& state) {
  const std::string engine = state.range(0) == 0 ? "decoupled" : "coupled";
  const fs::path file = BenchDir() / "slammer_case.txt";
  if (!fs::exists(file)) {
    std::string text;
    AppendValues(Motion(77, 9000, 0.01), &text, 1);
    std::ofstream(file, std::ios::binary) << text;
  }
  const Scenario scenario = LoadScenarioFromText(
      "name: slammer\nbody: {kind: modal, height: 20, shear_wave_velocity: 300, damping: {ratio: 0.25}}\n"
      "interface: {condition: free, sliding: downslope-only, yield_acceleration_g: 0.1}\n"
      "excitation: {kind: record, format: column, units: g, dt: 0.01, tail: 2, file: " + file.string() + "}\n"
      "simulation: {output_dt: 0.01, scheme: slammer}\n",
      "slammer.yaml", ".", BuiltinScenarioSections());
  const Engine& run = EngineRegistry::Global().Get(engine);
  for (auto _ : state) {
    if (state.range(1) == 0) {
      benchmark::DoNotOptimize(SummarizeSlammerFlexible(engine, scenario).permanent);
    } else {
      benchmark::DoNotOptimize(Summarize(run.Run(scenario)).permanent_sliding);
    }
  }
}
BENCHMARK(BM_SlammerCase)->Args({0, 0})->Args({0, 1})->Args({1, 0})->Args({1, 1})->Unit(benchmark::kMicrosecond)->MinTime(1.0);

// A stand-in for SLAMMER's bundle of 2,133 records (18.65 M samples, about 226 MB of text), which
// we do not have: 2,133 generated column files (PGA 0.3 g, in g as "%.5E", about 12 bytes a value),
// dt 0.005, 0.01 and 0.02 s in turn, of 2,000 to 15,488 samples (spread evenly by a stride through
// the range; the last record takes what makes the total 18,650,000). Written once.
constexpr int kBundleRecords = 2133;
constexpr std::size_t kBundleSamples = 18'650'000;

std::size_t BundleRecordSize(int r) {
  if (r + 1 < kBundleRecords) return 2000 + static_cast<std::size_t>(r) * 7919 % 13489;
  std::size_t others = 0;
  for (int k = 0; k + 1 < kBundleRecords; ++k) others += BundleRecordSize(k);
  return kBundleSamples - others;
}

double BundleRecordDt(int r) { return r % 3 == 0 ? 0.005 : r % 3 == 1 ? 0.01 : 0.02; }

fs::path WriteBundle() {
  const fs::path dir = BenchDir() / "bundle";
  const fs::path done = dir / "complete";
  if (fs::exists(done)) return dir;
  fs::create_directories(dir);
  std::string text;
  char buffer[32];
  for (int r = 0; r < kBundleRecords; ++r) {
    const std::vector<double> a = Motion(5000 + r, BundleRecordSize(r), BundleRecordDt(r));
    text.clear();
    for (double value : a) {
      const int n = std::snprintf(buffer, sizeof buffer, "%.5E\n", value / kStandardGravity);
      text.append(buffer, n);
    }
    std::ofstream(dir / ("b" + std::to_string(r) + ".txt"), std::ios::binary) << text;
  }
  std::ofstream(done) << "2133 records\n";
  return dir;
}

// The manifest: one row a record, ky 0.1 g, `engine`.
std::string WriteBundleManifest(const std::string& engine) {
  const fs::path dir = WriteBundle();
  std::string manifest = "id,record,dt,ky_g,engine\n";
  for (int r = 0; r < kBundleRecords; ++r) {
    char dt[16];
    std::snprintf(dt, sizeof dt, "%g", BundleRecordDt(r));
    manifest += "b" + std::to_string(r) + ",bundle/b" + std::to_string(r) + ".txt," + dt + ",0.1," + engine + "\n";
  }
  const std::string path = (BenchDir() / ("manifest-bundle-" + engine + ".csv")).string();
  std::ofstream(path) << manifest;
  return path;
}

// SLAMMER's flexible analyses' slope (H 20 m, Vs 300 m/s, T = 0.27 s, 25 % damping), downslope-only,
// its steps (scheme: slammer); the rows' ky_g sets the yield.
std::string WriteSlammerSlopeScenario() {
  const std::string path = (BenchDir() / "slammer_slope.yaml").string();
  std::ofstream(path) << "name: slammer_slope\n"
                         "body: {kind: modal, height: 20, shear_wave_velocity: 300, damping: {ratio: 0.25}}\n"
                         "interface: {condition: free, sliding: downslope-only, yield_acceleration_g: 0.1}\n"
                         "excitation: {kind: pulse, amplitude: 0.0, length: 1.0}\n"
                         "simulation: {output_dt: 0.01, scheme: slammer}\n";
  return path;
}

// Args: analysis (0: newmark on the built-in rigid block, 1: decoupled, 2: coupled, both with
// scheme: slammer on SLAMMER's slope), threads. Wall time (real) and the process's CPU time.
void BM_Bundle(benchmark::State& state) {
  static const char* const kEngines[] = {"newmark", "decoupled", "coupled"};
  cli::BatchOptions options;
  options.manifest = WriteBundleManifest(kEngines[state.range(0)]);
  options.out = (BenchDir() / "out-bundle").string();
  if (state.range(0) != 0) options.scenario = WriteSlammerSlopeScenario();
  options.threads = static_cast<unsigned>(state.range(1));
  options.progress = false;
  for (auto _ : state) {
    state.PauseTiming();
    fs::remove_all(options.out);
    state.ResumeTiming();
    benchmark::DoNotOptimize(cli::RunBatch(options));
  }
  state.counters["cases"] = kBundleRecords;
}
BENCHMARK(BM_Bundle)
    ->Args({0, 1})->Args({0, 2})->Args({1, 1})->Args({1, 2})->Args({2, 1})->Args({2, 2})
    ->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime()->MeasureProcessCPUTime();

// Parsing the bundle's files alone, one after the other on one thread (reading included): the
// column reader on files of a batch's size, MB/s of text. Also writes the bundle's manifests and
// slope, for timing `slidelab batch` on them (README.md, bench/paired_timing.py).
void BM_ParseBundle(benchmark::State& state) {
  const fs::path dir = WriteBundle();
  for (const char* engine : {"newmark", "decoupled", "coupled"}) WriteBundleManifest(engine);
  WriteSlammerSlopeScenario();
  std::vector<std::pair<std::string, double>> files;
  std::int64_t bytes = 0;
  for (int r = 0; r < kBundleRecords; ++r) {
    files.emplace_back((dir / ("b" + std::to_string(r) + ".txt")).string(), BundleRecordDt(r));
    bytes += static_cast<std::int64_t>(fs::file_size(files.back().first));
  }
  std::size_t values = 0;
  for (auto _ : state) {
    values = 0;
    for (const auto& [path, dt] : files) values += ReadRecord(path, RecordFormat::kColumn, dt).values.size();
    benchmark::DoNotOptimize(values);
  }
  state.SetBytesProcessed(bytes * state.iterations());
  state.counters["values"] = static_cast<double>(values);
}
BENCHMARK(BM_ParseBundle)->Unit(benchmark::kMillisecond)->MinTime(2.0);

BENCHMARK(BM_Batch)->Args({2000, 1})->Args({20, 3})->Args({200, 3})->Args({2000, 3})->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

}  // namespace
}  // namespace slidelab
