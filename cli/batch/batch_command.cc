// slidelab batch MANIFEST.csv --out DIR [--scenario BASE.yaml] [--threads N] [--shard i/N] [--series]
#include "cli/batch/batch_runner.h"
#include "cli/common/commands.h"

namespace slidelab::cli {

void AddBatchCommand(CLI::App& app, Action* action) {
  auto options = std::make_shared<BatchOptions>();
  auto shard = std::make_shared<std::string>();
  CLI::App* command = app.add_subcommand(
      "batch", "run every case of a manifest (one row per case) on all cores; append one row per case to DIR/results.csv "
               "(docs/batch.md)");
  command->add_option("manifest", options->manifest, "the manifest (CSV with columns id, record, ...)")->required();
  command->add_option("--out", options->out, "output folder (results.csv; series/ with --series)")->required();
  command->add_option("--scenario", options->scenario, "base scenario the rows' overrides apply to (default: a rigid block)");
  command->add_option("--threads", options->threads, "worker threads (default: every core)");
  command->add_option("--shard", *shard, "i/N: run only the rows whose index (from 0) mod N is i (Slurm job arrays)");
  command->add_flag("--series", options->series, "also write each case's time series CSV and JSON under DIR/series/");
  AddProgressFlag(command, &options->progress);
  command->callback([action, options, shard] {
    *action = [options, shard] {
      if (!shard->empty()) ParseShard(*shard, &options->shard_index, &options->shard_count);
      return RunBatch(*options);
    };
  });
}

}  // namespace slidelab::cli
