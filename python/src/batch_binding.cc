// The batch from Python: cases given as a manifest's text (built by slidelab.batch from dicts), whose
// records are files or arrays in memory, run by the command's own RunCase on every core with the GIL
// released; one results row per case, in the cases' order.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <atomic>
#include <map>
#include <thread>

#include "bindings.h"
#include "cli/batch/batch_cases.h"
#include "cli/batch/batch_manifest.h"
#include "cli/batch/batch_results.h"
#include "core/base/error.h"
#include "core/io/records/record_reader.h"
#include "core/motion/intensity_measures.h"
#include "engines/api/engine_registry.h"
#include "engines/builtin_engines.h"

namespace slidelab::python {

namespace {

// A row of results.csv's columns (docs/batch.md); sliding and ky_kmax are None where the file leaves them
// empty. max_abs_sliding_m and its old name max_sliding_m hold the same value.
using Row = std::tuple<std::string, std::string, std::string, std::string, double, std::optional<double>,
                       std::optional<double>, std::optional<double>, double, double, double, double,
                       std::optional<double>, double, std::string, std::string, std::string, std::string>;

Row ToRow(const cli::ResultRow& row) {
  const bool ok = row.status == "ok";
  const std::optional<double> max_sliding = ok ? std::optional<double>(row.max_sliding) : std::nullopt;
  return Row{row.id, row.record, row.engine, row.polarity, row.ky_g,
             ok ? std::optional<double>(row.permanent_sliding) : std::nullopt, max_sliding, max_sliding, row.pga_g,
             row.pgv, row.arias, row.d5_95, row.ky_kmax >= 0.0 ? std::optional<double>(row.ky_kmax) : std::nullopt,
             row.wall_time_s, row.status, row.message, row.scheme, row.path};
}

struct BatchOutput {
  std::vector<Row> rows;
  std::vector<std::string> bad_rows;  // manifest rows that could not run, with their messages
};

// `arrays` maps a record cell ("array:K") to its samples in the row's units; `base_text` is the base
// scenario's YAML (or JSON), named `base_name` in messages, its records resolved against `base_dir`.
BatchOutput Batch(const std::string& manifest_text, const std::string& manifest_name, const std::string& base_text,
                  const std::string& base_name, const std::string& base_dir,
                  const std::map<std::string, py::array_t<double, py::array::c_style | py::array::forcecast>>& arrays,
                  unsigned threads) {
  EngineRegistry::Global();  // registered before any thread starts, as RunBatch does
  const cli::Manifest manifest = cli::ParseManifest(manifest_text, manifest_name);
  BatchOutput output;
  for (const auto& bad : manifest.bad_rows) output.bad_rows.push_back(bad.message);
  if (!output.bad_rows.empty()) return output;  // nothing runs when a case is bad (checks before runs)

  cli::BatchContext context;
  context.base_text = base_text;
  context.base_name = base_name;
  context.base_dir = base_dir;
  context.manifest_path = manifest_name;
  {
    const auto& entry = context.scenarios.Get("", [&] {
      return LoadScenarioFromText(base_text, base_name, base_dir, BuiltinScenarioSections());
    });
    if (!entry.value) throw InputError(entry.error);
  }
  // The arrays become the context's loaded records, so RunCase finds them as if it had read them.
  for (const cli::BatchCase& batch_case : manifest.cases) {
    const auto found = arrays.find(batch_case.record.text);
    if (found == arrays.end()) continue;
    const auto& samples = found->second;
    const std::string where = manifest_name + ":" + std::to_string(batch_case.line) + ": id " + batch_case.id;
    if (samples.ndim() != 1 || samples.shape(0) < 2) {
      throw InputError(where + ": record: an array record must be 1-D with at least 2 samples");
    }
    if (batch_case.record.dt <= 0.0) throw InputError(where + ": dt: an array record needs its dt (s, > 0)");
    context.records.Get(batch_case.record.cache_key(), [&] {
      cli::LoadedRecord loaded;
      const double to_si = RecordUnitsToSi(batch_case.record.units.value_or(RecordUnits::kG));
      loaded.acceleration.assign(samples.data(), samples.data() + samples.shape(0));
      for (double& value : loaded.acceleration) value *= to_si;
      loaded.dt = batch_case.record.dt;
      loaded.intensity = ComputeIntensity(loaded.acceleration, loaded.dt);
      return loaded;
    });
  }

  const std::size_t count = manifest.cases.size();
  std::vector<cli::CaseOutcome> outcomes(count);
  {
    py::gil_scoped_release release;
    unsigned pool_size = threads ? threads : std::max(1u, std::thread::hardware_concurrency());
    pool_size = static_cast<unsigned>(std::min<std::size_t>(pool_size, std::max<std::size_t>(count, 1)));
    // Runs of consecutive cases (at most 16) per thread, as RunBatch hands them out.
    constexpr std::size_t kChunk = 16;
    std::atomic<std::size_t> next{0};
    auto work = [&] {
      for (std::size_t begin = next.fetch_add(kChunk); begin < count; begin = next.fetch_add(kChunk)) {
        for (std::size_t i = begin; i < std::min(count, begin + kChunk); ++i) {
          outcomes[i] = cli::RunCase(manifest.cases[i], &context);
        }
      }
    };
    std::vector<std::thread> pool;
    for (unsigned t = 1; t < pool_size; ++t) pool.emplace_back(work);
    work();
    for (auto& thread : pool) thread.join();
  }
  for (const auto& outcome : outcomes) {
    if (outcome.row) output.rows.push_back(ToRow(*outcome.row));
    else output.bad_rows.push_back(outcome.bad_row);
  }
  return output;
}

}  // namespace

void BindBatch(py::module_& module) {
  module.attr("RESULTS_HEADER") = cli::ResultsHeader();
  module.attr("BUILT_IN_BASE_SCENARIO") = cli::BuiltInBaseScenario();
  module.def("batch", [](const std::string& manifest_text, const std::string& manifest_name, const std::string& base_text,
                         const std::string& base_name, const std::string& base_dir,
                         const std::map<std::string, py::array_t<double, py::array::c_style | py::array::forcecast>>& arrays,
                         unsigned threads) {
    BatchOutput output = Batch(manifest_text, manifest_name, base_text, base_name, base_dir, arrays, threads);
    return std::make_pair(std::move(output.rows), std::move(output.bad_rows));
  }, py::arg("manifest_text"), py::arg("manifest_name"), py::arg("base_text"), py::arg("base_name"), py::arg("base_dir"),
     py::arg("arrays"), py::arg("threads") = 0);
}

}  // namespace slidelab::python
