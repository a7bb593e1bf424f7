#include "cli/batch/batch_runner.h"

#include <atomic>
#include <charconv>
#include <filesystem>
#include <iostream>
#include <memory>
#include <mutex>
#include <thread>
#include <unordered_map>
#include <vector>

#include "cli/batch/batch_cases.h"
#include "cli/batch/batch_manifest.h"
#include "cli/batch/batch_results.h"
#include "cli/common/output_name.h"
#include "core/base/error.h"
#include "core/base/text_file.h"
#include "core/base/progress_bar.h"
#include "core/io/records/record_reader.h"
#include "engines/api/engine_registry.h"
#include "engines/builtin_engines.h"

namespace slidelab::cli {

void ParseShard(const std::string& text, std::size_t* index, std::size_t* count) {
  const std::size_t slash = text.find('/');
  auto parse = [](std::string_view part, std::size_t* value) {
    auto [end, error] = std::from_chars(part.data(), part.data() + part.size(), *value);
    return error == std::errc() && end == part.data() + part.size() && !part.empty();
  };
  const std::string_view whole(text);
  if (slash == std::string::npos || !parse(whole.substr(0, slash), index) || !parse(whole.substr(slash + 1), count) ||
      *count == 0 || *index >= *count) {
    throw InputError("--shard " + text + ": must be i/N with 0 <= i < N (i from 0, e.g. $SLURM_ARRAY_TASK_ID/10)");
  }
}

int RunBatch(const BatchOptions& options) {
  // The registry is made before any thread starts (its first use registers the engines); each engine
  // is made, a physics engine's module opened, by the first case that asks for it (under the
  // registry's lock).
  EngineRegistry::Global();
  const Manifest manifest = ParseManifest(ReadTextFile(options.manifest, "manifest"), options.manifest);
  if (options.series) CheckSeriesNames(manifest, options.manifest);
  CheckOutputFolder(options.out);

  BatchContext context;
  context.out_dir = options.out;
  context.series = options.series;
  context.manifest_path = options.manifest;
  if (options.scenario.empty()) {
    context.base_text = BuiltInBaseScenario();
    context.base_name = "built-in base scenario";
    context.base_dir = ".";
  } else {
    context.base_text = ReadTextFile(options.scenario, "scenario");
    context.base_name = options.scenario;
    const std::string dir = std::filesystem::path(options.scenario).parent_path().string();
    context.base_dir = dir.empty() ? "." : dir;
  }
  // The base must load by itself: a broken base stops the batch before anything runs.
  {
    const auto& entry = context.scenarios.Get("", [&] {
      return LoadScenarioFromText(context.base_text, context.base_name, context.base_dir, BuiltinScenarioSections());
    });
    if (!entry.value) throw InputError(entry.error);
  }

  ResultsFile results(options.out);
  std::vector<const BatchCase*> todo;
  std::size_t already = 0;
  for (const BatchCase& batch_case : manifest.cases) {
    if (batch_case.row_index % options.shard_count != options.shard_index) continue;
    if (results.done().count(batch_case.result_key())) {
      ++already;
      continue;
    }
    todo.push_back(&batch_case);
  }
  std::size_t bad_rows = 0;
  for (const BadRow& bad : manifest.bad_rows) {
    std::cerr << "slidelab: bad row skipped: " << bad.message << "\n";
    ++bad_rows;
  }

  unsigned threads = options.threads ? options.threads : std::max(1u, std::thread::hardware_concurrency());
  threads = static_cast<unsigned>(std::min<std::size_t>(threads, std::max<std::size_t>(todo.size(), 1)));
  // Threads take runs of consecutive cases of one record (at most kChunk), so that two threads do
  // not wait on the same record's reading while the other records lie idle.
  constexpr std::size_t kChunk = 16;
  std::vector<std::size_t> chunk_begin;
  for (std::size_t i = 0; i < todo.size(); ++i) {
    if (chunk_begin.empty() || i - chunk_begin.back() >= kChunk ||
        todo[i]->record.cache_key() != todo[i - 1]->record.cache_key()) {
      chunk_begin.push_back(i);
    }
  }
  chunk_begin.push_back(todo.size());
  // The cases left of each record: the last one to finish lets its samples go.
  std::unordered_map<std::string, std::size_t> record_group;
  std::vector<std::size_t> group_of(todo.size());
  for (std::size_t i = 0; i < todo.size(); ++i) {
    group_of[i] = record_group.emplace(todo[i]->record.cache_key(), record_group.size()).first->second;
  }
  std::vector<std::string> group_key(record_group.size());
  for (const auto& [key, group] : record_group) group_key[group] = key;
  std::unique_ptr<std::atomic<std::size_t>[]> cases_left(new std::atomic<std::size_t>[group_key.size()]);
  for (std::size_t group = 0; group < group_key.size(); ++group) cases_left[group] = 0;
  for (std::size_t group : group_of) ++cases_left[group];
  std::atomic<std::size_t> next_chunk{0};
  std::atomic<std::size_t> ok{0}, skipped{0}, failed{0}, runtime_bad{0};
  std::mutex error_mutex;
  {
    ProgressBar progress("", "cases", todo.size(), options.progress);
    auto run_case = [&](const BatchCase& batch_case) {
      const CaseOutcome outcome = RunCase(batch_case, &context);
      if (outcome.row) {
        try {
          results.Append(*outcome.row);
        } catch (const std::exception& error) {
          // The row is lost (disk full, file gone); the batch goes on and says so.
          std::lock_guard<std::mutex> lock(error_mutex);
          std::cerr << "\nslidelab: " << error.what() << "\n";
          ++failed;
          progress.Advance();
          return;
        }
        if (outcome.row->status == "ok") ++ok;
        else if (outcome.row->status == "skipped") ++skipped;
        else ++failed;
      } else {
        ++runtime_bad;
        std::lock_guard<std::mutex> lock(error_mutex);
        std::cerr << "\nslidelab: bad row skipped: " << outcome.bad_row << "\n";
      }
      progress.Advance();
    };
    auto work = [&] {
      for (std::size_t chunk = next_chunk++; chunk + 1 < chunk_begin.size(); chunk = next_chunk++) {
        for (std::size_t i = chunk_begin[chunk]; i < chunk_begin[chunk + 1]; ++i) {
          run_case(*todo[i]);
          if (--cases_left[group_of[i]] == 0) context.records.Forget(group_key[group_of[i]]);
        }
      }
    };
    std::vector<std::thread> pool;
    for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work);
    work();
    for (auto& thread : pool) thread.join();
  }
  bad_rows += runtime_bad;
  std::cerr << "batch: " << todo.size() << " cases run (" << ok << " ok, " << skipped << " skipped, " << failed
            << " failed, " << runtime_bad << " bad input), " << already << " already in " << results.path() << ", "
            << manifest.bad_rows.size() << " bad manifest rows; shard " << options.shard_index << "/" << options.shard_count
            << ", " << threads << " threads\n";
  if (bad_rows) return kExitBadInput;
  if (failed) return kExitRunFailed;
  if (skipped) return kExitUnsupported;
  return kExitOk;
}

}  // namespace slidelab::cli
